#pragma once
// hgv_actuator_check (`./bench/hil check-actuator`): its options and app class. The mapping file
// says how to talk to the actuator; its emulator: section (or the defaults: the paper's servo)
// is the servo model the feedback is compared with.

#include "hgv/cmdline/app.h"

#include <string>

namespace hgv::can {

struct ActuatorCheckOptions {
  std::string config_file;
  std::string interface;  // can0, vcan0, or a cannelloni spec "local=IP:PORT,remote=IP:PORT"
  std::string junit_file = "actuator_check.xml";
  double tolerance_deg = 0.05;
  double servo_timeout_s = -1.0;  // -1: the config's emulator.command_timeout_s
  bool no_fault_commands = false;
};

void AddActuatorCheckOptions(cmdline::App& app, ActuatorCheckOptions& options);

class ActuatorCheckApp {
 public:
  explicit ActuatorCheckApp(ActuatorCheckOptions options) : options_(std::move(options)) {}
  int Run();  // 0 every check passed, 1 one failed

 private:
  ActuatorCheckOptions options_;
};

}  // namespace hgv::can
