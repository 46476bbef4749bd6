// hil_dds_bridge: the actuator bridge participant (DDS <-> CAN). Started by hil_launcher, or by
// hand with the same options, e.g. against real servos on can0 with their mapping file.
#include <iostream>

#include <CLI/CLI.hpp>

#include "hgv/config/bench_config.h"
#include "bridge_node.h"
#include "hgv/config/can_mapping_loader.h"

int main(int argc, char** argv) {
  CLI::App app{"HGV bench: actuator bridge participant (DDS <-> CAN)"};
  hgv::dds::NodeOptions options;
  std::string interface;
  std::string mapping_file;
  hgv::dds::AddNodeOptions(app, options);
  app.add_option("--interface", interface, "CAN interface (overrides the mapping's bus.interface)");
  app.add_option("--mapping", mapping_file, "CAN mapping YAML (actuator_bridge/README.md)")
      ->required()
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  hgv::dds::InstallStopSignals();
  try {
    const hgv::bench::ScenarioConfig config = hgv::bench::LoadScenarioConfig(options.config_path);
    const hgv::bench::BenchConfig bench = hgv::bench::ParseBenchConfig(config);
    hgv::can::CanMappingConfig mapping = hgv::config::LoadCanMappingFile(mapping_file);
    if (!interface.empty()) mapping.bus.interface = interface;
    hgv::participants::BridgeNode node(mapping, bench, options);
    return node.Run();
  } catch (const std::exception& e) {
    std::cerr << "bridge: " << e.what() << "\n";
    return 1;
  }
}
