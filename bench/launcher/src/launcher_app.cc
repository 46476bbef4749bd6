#include "hgv/launcher/launcher_app.h"

#include <filesystem>
#include <iostream>

#include "hgv/dds/participant.h"
#include "hgv/launcher/can_setup.h"
#include "hgv/launcher/host_can.h"
#include "hgv/launcher/session.h"
#include "hgv/launcher/uml_guest.h"
#include "hgv/report/run_folder.h"

namespace hgv::launcher {

namespace fs = std::filesystem;

bool LauncherApp::LoadConfig() {
  try {
    if (!fs::is_regular_file(options_.config_path)) {
      throw bench::ConfigError(options_.config_path + ": no such file");
    }
    config_ = bench::LoadScenarioConfig(options_.config_path);
    bench_ = bench::ParseBenchConfig(config_);
    dds::CheckQosProfiles(bench_.dds.qos_profiles, bench_.dds.participant_profile);
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << "\nnothing was started\n";
    return false;
  }
  return true;
}

void LauncherApp::MakeRunFolder() {
  options_.out = report::MakeRunFolder(options_.out, config_.name + "-hil");
  fs::create_directories(options_.out + "/logs");
  if (!options_.inside_uml) {
    report::CopyFile(options_.config_path, options_.out + "/config.yaml");
  }
}

// The guest when asked for, or when the CAN path needs an interface this host cannot have
// (cannelloni needs no CAN interface: it runs on any host).
bool LauncherApp::NeedsUmlGuest() const {
  if (options_.inside_uml) return false;
  const bool can = bench_.actuator_path == bench::ActuatorPath::kCan;
  const auto env = bench_.can.environment;
  const bool socketcan = bench_.can.backend == "socketcan";
  return env == bench::CanEnvironment::kUml ||
         (can && socketcan && env == bench::CanEnvironment::kAuto &&
          !HostHasCanInterface(bench_.can.interface));
}

int LauncherApp::Run() {
  if (!LoadConfig()) return 2;
  try {
    MakeRunFolder();
    const std::string& out = options_.out;
    const bool can = bench_.actuator_path == bench::ActuatorPath::kCan;
    if (can) {
      try {
        PrepareCanMapping(config_, bench_, out);
      } catch (const bench::ConfigError& e) {
        std::cerr << "config error: " << e.what() << "\nnothing was started\n";
        return 2;
      }
    }
    SessionOptions session{options_.config_path, out, "host", options_.stop_file};
    if (options_.inside_uml) session.environment = "user-mode-linux";
    if (NeedsUmlGuest()) return RunInsideUml(bench_, options_.config_path, out);
    return RunSession(config_, bench_, session);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hgv::launcher
