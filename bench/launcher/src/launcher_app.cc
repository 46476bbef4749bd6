#include "hgv/launcher/launcher_app.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "hgv/dds/participant.h"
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
    if (options_.inside_uml) {
      plan_ = config::LoadRunPlan(options_.config_path);  // the host launcher's plan
    } else {
      resolved_ = config::ResolveRunPlan(options_.config_path, static_cast<int>(getpid()));
      plan_ = resolved_.plan;
    }
    dds::CheckQosProfiles(plan_.bench.dds.qos_profiles, plan_.bench.dds.participant_profile);
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << "\nnothing was started\n";
    return false;
  }
  return true;
}

void LauncherApp::MakeRunFolder() {
  options_.out = report::MakeRunFolder(options_.out, plan_.scenario.name + "-hil");
  fs::create_directories(options_.out + "/logs");
  if (!options_.inside_uml) {
    report::CopyFile(options_.config_path, options_.out + "/config.yaml");
  }
}

// The plan every process of the run reads; the launcher itself runs on what it reads back.
void LauncherApp::WritePlan() {
  const std::string path = config::RunPlanPath(options_.out);
  config::WriteRunPlan(resolved_, path);
  plan_ = config::LoadRunPlan(path);
  if (plan_.bench.actuator_path == bench::ActuatorPath::kCan &&
      plan_.bench.participants.servo_emulator == bench::Launch::kExternal) {
    config::WriteCanMappingFile(resolved_, ExternalCanMappingPath(options_.out));
  }
}

// The guest when asked for, or when the CAN path needs an interface this host cannot have
// (cannelloni needs no CAN interface: it runs on any host).
bool LauncherApp::NeedsUmlGuest() const {
  if (options_.inside_uml) return false;
  const bench::BenchConfig& bench = plan_.bench;
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  const auto env = bench.can.environment;
  const bool socketcan = bench.can.backend == "socketcan";
  return env == bench::CanEnvironment::kUml ||
         (can && socketcan && env == bench::CanEnvironment::kAuto &&
          !HostHasCanInterface(bench.can.interface));
}

int LauncherApp::Run() {
  if (!LoadConfig()) return 2;
  try {
    MakeRunFolder();
    if (!options_.inside_uml) WritePlan();
    SessionOptions session{options_.out, "host", options_.stop_file};
    if (options_.inside_uml) session.environment = "user-mode-linux";
    if (NeedsUmlGuest()) return RunInsideUml(plan_, options_.out);
    return RunSession(plan_, session);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hgv::launcher
