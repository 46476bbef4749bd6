// hgv_can_bridge_probe: drives the bridge's CAN half (CanServoBridge) through a command sequence
// and prints what came back as JSON (bridge_probe.h). The vcan tests and a person at a rig use it;
// the DDS bridge does not.

#include "hgv/cmdline/app.h"

#include <iostream>

#include "bridge_probe.h"
#include "bridge_probe_options.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{
      "Drive the bridge's CAN half and report as JSON (see actuator_bridge/README.md)"};
  hgv::can::ProbeOptions options;
  hgv::can::AddProbeOptions(app, options);
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    hgv::can::BridgeProbe probe(options);
    return probe.Run();
  } catch (const std::exception& e) {
    std::cerr << "hgv_can_bridge_probe: " << e.what() << "\n";
    return 1;
  }
}
