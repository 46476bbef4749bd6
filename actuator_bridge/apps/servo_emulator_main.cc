// hgv_servo_emulator: the three surface servos on a CAN interface (README.md). Ends on SIGINT or
// SIGTERM, or after --duration-s, and then writes its counters as JSON (servo_emulator_app.h).

#include "hgv/cmdline/app.h"

#include <iostream>

#include "servo_emulator_app.h"
#include "servo_emulator_options.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{
      "Emulated hydraulic surface servos on SocketCAN (see actuator_bridge/README.md)"};
  hgv::can::EmulatorOptions options;
  hgv::can::AddEmulatorOptions(app, options);
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    hgv::can::ServoEmulatorApp emulator(options);
    return emulator.Run();
  } catch (const std::exception& e) {
    std::cerr << "hgv_servo_emulator: " << e.what() << "\n";
    return 1;
  }
}
