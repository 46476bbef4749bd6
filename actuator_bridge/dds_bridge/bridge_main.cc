// hil_dds_bridge: the actuator bridge participant (DDS <-> CAN). Started by hil_launcher, or by
// hand with the same options, e.g. against real servos on can0 with their mapping file.
#include <string>

#include <CLI/CLI.hpp>

#include "bridge_node.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/node/node_main.h"

namespace {

// The bridge's own options: the CAN mapping, and the interface that overrides its bus.interface.
struct BridgeHooks {
  std::string interface;
  std::string mapping_file;

  void AddOptions(CLI::App& app) {
    app.add_option("--interface", interface,
                   "CAN interface (overrides the mapping's bus.interface)");
    app.add_option("--mapping", mapping_file, "CAN mapping YAML (actuator_bridge/README.md)")
        ->required()
        ->check(CLI::ExistingFile);
  }
  int Run(const hgv::bench::ScenarioConfig&, const hgv::bench::BenchConfig& bench,
          const hgv::dds::NodeOptions& options) {
    hgv::can::CanMappingConfig mapping = hgv::config::LoadCanMappingFile(mapping_file);
    if (!interface.empty()) mapping.bus.interface = interface;
    hgv::participants::BridgeNode node(mapping, bench, options);
    return node.Run();
  }
};

}  // namespace

int main(int argc, char** argv) {
  return hgv::dds::NodeMain("bridge", "HGV bench: actuator bridge participant (DDS <-> CAN)", argc,
                            argv, BridgeHooks{});
}
