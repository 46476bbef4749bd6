#include "actuator_check_app.h"

#include <fstream>
#include <iostream>

#include "actuator_check.h"
#include "actuator_check_report.h"
#include "hgv/can/bus_factory.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/emulator_config_loader.h"

namespace hgv::can {

void AddActuatorCheckOptions(cmdline::App& app, ActuatorCheckOptions& o) {
  app.AddOption("-c,--config", o.config_file, "CAN mapping YAML of the actuator")
      .Check(cmdline::Check::ExistingFile())
      .Required();
  app.AddOption("-i,--interface", o.interface,
                "can0, vcan0, ... or a cannelloni spec local=IP:PORT,remote=IP:PORT "
                "(overrides bus.interface)");
  app.AddOption("--junit", o.junit_file, "JUnit XML report");
  app.AddOption("--tolerance-deg", o.tolerance_deg, "feedback vs servo model")
      .Check(cmdline::Check::PositiveNumber());
  app.AddOption("--servo-timeout-s", o.servo_timeout_s,
                "the servo's own command timeout (default: emulator.command_timeout_s)");
  app.AddFlag("--no-fault-commands", o.no_fault_commands,
              "the servo ignores FaultCommand (allowed): skip that check");
}

int ActuatorCheckApp::Run() {
  CanMappingConfig mapping = config::LoadCanMappingFile(options_.config_file);
  const EmulatorConfig model = config::LoadEmulatorConfigFile(options_.config_file);
  if (!options_.interface.empty()) {
    mapping.bus.interface = options_.interface;
    mapping.bus.backend =
        options_.interface.find("local=") != std::string::npos ? "cannelloni" : "socketcan";
  }
  CheckOptions o;
  o.model = model.params;
  o.servo_period_s = model.servo_period_s;
  o.tolerance_deg = options_.tolerance_deg;
  o.servo_timeout_s =
      options_.servo_timeout_s > 0 ? options_.servo_timeout_s : model.command_timeout_s;
  o.fault_commands = !options_.no_fault_commands;
  const BusConfig bus = mapping.bus;
  ActuatorChecker checker(mapping, o, [bus] { return MakeCanBus(bus, false); });
  std::cout << "check-actuator: " << bus.backend << " " << bus.interface << ", servo model "
            << model.params.bandwidth_radps << " rad/s, tolerance " << o.tolerance_deg << " deg\n";
  const std::vector<CheckResult> results = checker.RunAll();
  PrintCheckTable(std::cout, results);
  std::ofstream(options_.junit_file) << JunitXml(results, bus.interface);
  std::cout << "JUnit XML: " << options_.junit_file << "\n";
  return AllPassed(results) ? 0 : 1;
}

}  // namespace hgv::can
