// hil_launcher [CONFIG] [--out DIR]: the distributed bench from one config file. Validates the
// whole config (scenario, bench section, QoS profiles) before starting anything, sets up the CAN
// interface (here, or the whole bench inside user-mode Linux), and runs every listed controller in
// lockstep over DDS (and CAN), supervised. ./bench/hil run calls it.
#include <ctime>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "hgv/config/bench_config.h"
#include "hgv/launcher/can_setup.h"
#include "hgv/config/scenario_config.h"
#include "hgv/node/bench_node.h"
#include "hgv/dds/participant.h"
#include "hgv/launcher/session.h"
#include "hgv/launcher/uml_guest.h"

namespace fs = std::filesystem;

namespace {

std::string DefaultRunFolder(const std::string& scenario) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + scenario + "-hil-" + stamp;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"HGV bench: distributed lockstep run over DDS and CAN"};
  std::string config_path = "config/paper.yaml";
  std::string out;
  bool inside_uml = false;
  std::string stop_file;
  app.add_option("config", config_path, "scenario YAML (default config/paper.yaml)");
  app.add_option("--out", out, "output folder (default runs/<scenario>-hil-<time>/)");
  app.add_flag("--inside-uml", inside_uml, "internal: this is the user-mode-linux guest")
      ->group("");
  app.add_option("--stop-file", stop_file, "internal: stop when this file appears")->group("");
  CLI11_PARSE(app, argc, argv);
  hgv::dds::InstallStopSignals();

  hgv::bench::ScenarioConfig config;
  hgv::bench::BenchConfig bench;
  try {
    if (!fs::is_regular_file(config_path)) {
      throw hgv::bench::ConfigError(config_path + ": no such file");
    }
    config = hgv::bench::LoadScenarioConfig(config_path);
    bench = hgv::bench::ParseBenchConfig(config);
    hgv::dds::CheckQosProfiles(bench.dds.qos_profiles, bench.dds.participant_profile);
  } catch (const std::exception& e) {
    std::cerr << "config error: " << e.what() << "\nnothing was started\n";
    return 2;
  }

  try {
    if (out.empty()) out = DefaultRunFolder(config.name);
    fs::create_directories(out);
    fs::create_directories(out + "/logs");
    if (!inside_uml)
      fs::copy_file(config_path, out + "/config.yaml", fs::copy_options::overwrite_existing);

    const bool can = bench.actuator_path == hgv::bench::ActuatorPath::kCan;
    if (can) {
      try {
        hgv::launcher::PrepareCanMapping(config, bench, out);
      } catch (const hgv::bench::ConfigError& e) {
        std::cerr << "config error: " << e.what() << "\nnothing was started\n";
        return 2;
      }
    }
    hgv::launcher::SessionOptions options{config_path, out, "host", stop_file};
    if (inside_uml) {
      options.environment = "user-mode-linux";
    } else {
      // The guest when asked for, or when the CAN path needs an interface this host cannot have.
      const auto env = bench.can.environment;
      // cannelloni needs no CAN interface: it runs on any host.
      const bool socketcan = bench.can.backend == "socketcan";
      const bool uml = env == hgv::bench::CanEnvironment::kUml ||
                       (can && socketcan && env == hgv::bench::CanEnvironment::kAuto &&
                        !hgv::launcher::HostHasCanInterface(bench.can.interface));
      if (uml) return hgv::launcher::RunInsideUml(bench, config_path, out);
    }
    return hgv::launcher::RunSession(config, bench, options);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
