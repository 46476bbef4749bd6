// hil_dds_bridge: the actuator bridge participant (DDS <-> CAN). Started by hil_launcher, or by
// hand with the same options; its CAN mapping is the run plan's (the config's bench.can.mapping,
// e.g. real servos' mapping file), --interface overrides its bus for a person at a rig.
#include <string>

#include "bridge_node.h"
#include "hgv/cmdline/app.h"
#include "hgv/node/node_main.h"

namespace {

// The bridge's own option: the interface that overrides the plan's bus.interface.
struct BridgeHooks {
  std::string interface;
  std::string can_report;

  void AddOptions(hgv::cmdline::App& app) {
    app.AddOption("--interface", interface,
                  "CAN interface (overrides the plan's can_mapping bus.interface)");
    app.AddOption("--can-report", can_report,
                  "write the CAN half's exit report here (JSON: counters, run start)");
  }
  int Run(const hgv::config::RunPlan& plan, const hgv::dds::NodeOptions& options) {
    if (plan.bench.actuator_path != hgv::bench::ActuatorPath::kCan) {
      throw hgv::dds::NodeError(plan.path + ": bench.actuator_path is not can: no bridge runs");
    }
    hgv::can::CanMappingConfig mapping = plan.mapping;
    if (!interface.empty()) mapping.bus.interface = interface;
    hgv::participants::BridgeNode node(mapping, plan.bench, options, plan.emulator, can_report);
    return node.Run();
  }
};

}  // namespace

int main(int argc, char** argv) {
  return hgv::dds::NodeMain("bridge", "HGV bench: actuator bridge participant (DDS <-> CAN)", argc,
                            argv, BridgeHooks{});
}
