// hgv_actuator_check: drives the actuator on the bus through the servo-side contract of
// actuator_bridge/README.md and prints a pass/fail table plus a JUnit XML file.
#include "hgv/cmdline/app.h"

#include <iostream>

#include "actuator_check_app.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{
      "Conformance check of a surface actuator on CAN (actuator_bridge/README.md)"};
  hgv::can::ActuatorCheckOptions options;
  hgv::can::AddActuatorCheckOptions(app, options);
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    return hgv::can::ActuatorCheckApp(options).Run();
  } catch (const std::exception& e) {
    std::cerr << "check-actuator: " << e.what() << "\n";
    return 2;
  }
}
