#include "hgv/config/can_mapping_document.h"

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "hgv/actuator/fault_profile.h"
#include "hgv/can/servo_emulator.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/can_placement.h"
#include "hgv/units.h"

namespace hgv::config {

namespace {

YAML::Node Ramp(const actuator::PiecewiseRamp& r, double scale) {
  YAML::Node n;
  n["before"] = r.before * scale;
  n["start"] = r.start_value * scale;
  n["end"] = r.end_value * scale;
  n["t_start_s"] = r.t_start_s;
  n["t_end_s"] = r.t_end_s;
  return n;
}

// A fault in the keys of hgv/config/fault_reader.h (the scenario's own).
YAML::Node Surface(const actuator::SurfaceFault& f) {
  YAML::Node n;
  n["mode"] = actuator::FaultModeName(f.mode);
  switch (f.mode) {
    case actuator::FaultMode::kNone:
      break;
    case actuator::FaultMode::kGainBias:
      n["gain"] = Ramp(f.gain, 1.0);
      n["bias_deg"] = Ramp(f.bias_rad, kRadToDeg);
      break;
    case actuator::FaultMode::kStuck:
      n["t_start_s"] = f.t_start_s;
      if (f.stuck_at_given_position) n["position_deg"] = f.stuck_position_rad * kRadToDeg;
      break;
    case actuator::FaultMode::kFloating:
      n["t_start_s"] = f.t_start_s;
      n["time_constant_s"] = f.floating_time_constant_s;
      break;
  }
  return n;
}

// The model-in-the-loop runner feeds the controller's u, before any limit, to the fault of eq. (14)
// and limits only the servo's position. Emulated servos must see the same u, so each servo's
// command range becomes what the int16 field carries at its scaling (real servos keep their own).
void WidenCommandRanges(const can::CanMappingConfig& source, YAML::Node& root) {
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    const double range =
        std::floor(32767.0 * source.servos[i].scaling.deflection_deg_per_bit * 0.98);
    YAML::Node r(YAML::NodeType::Sequence);
    r.push_back(-range);
    r.push_back(range);
    root["servos"][can::SurfaceName(i)]["command_range_deg"] = r;
  }
}

}  // namespace

YAML::Node CanMappingDocument(const bench::ScenarioConfig& config,
                              const bench::BenchConfig& bench) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(bench.can.mapping);
  } catch (const YAML::Exception& e) {
    throw ConfigError(bench.can.mapping + ": " + e.what());
  }
  if (bench.can.environment == bench::CanEnvironment::kSplit) {
    // The bridge's view: the gateway in the guest, over UDP (can_placement.h).
    root["bus"]["backend"] = "cannelloni";
    root["bus"]["interface"] = SplitBridgeLink();
  } else {
    root["bus"]["backend"] = bench.can.backend;
    root["bus"]["interface"] = bench.can.interface;
  }
  root["timing"]["command_period_s"] = config.steps.control_period_s;
  // Lockstep: a step may take far longer than its period in wall time (user-mode Linux, a loaded
  // machine). The wall-clock timeouts of bridge and servos must not fire then, or the fail-safe
  // would inject hold/neutral commands and the run would depend on timing. The launcher's own
  // supervision (step timeout, heartbeats, process exits) catches a real stall instead.
  const double wall_timeout_s = bench.supervision.step_timeout_s;
  root["timing"]["heartbeat_timeout_s"] = wall_timeout_s;
  root["timing"]["feedback_timeout_s"] = wall_timeout_s;
  root["timing"]["command_timeout_s"] = wall_timeout_s;
  // The servos' own command timeout must exceed the bridge's by its keepalive (emulator_config.h).
  root["emulator"]["command_timeout_s"] = 1.25 * wall_timeout_s + 1.0;
  if (bench.participants.servo_emulator == bench::Launch::kLaunch &&
      bench.can.actuator_command.empty()) {
    WidenCommandRanges(LoadCanMappingFile(bench.can.mapping), root);
  }
  YAML::Node emu = root["emulator"];
  emu["clock"] = can::EmulatorClockName(can::EmulatorClock::kLockstep);
  emu["servo_period_s"] = config.steps.plant_step_s;
  emu["bandwidth_radps"] = config.servo.bandwidth_radps;
  emu["position_limit_deg"] = config.servo.position_limit_rad * kRadToDeg;
  emu["rate_limit_degps"] = config.servo.rate_limit_radps * kRadToDeg;
  YAML::Node profile;
  profile["name"] = kScenarioFaultProfile;
  // Faults injected by the bridge on the command path: the servos themselves stay healthy, or
  // they would be applied twice.
  const bool servo_side = bench.faults.injection == bench::FaultInjection::kServoEmulator;
  for (int i = 0; i < 3; ++i) {
    profile["surfaces"][actuator::SurfaceName(i)] =
        Surface(servo_side ? config.faults[i] : actuator::SurfaceFault{});
  }
  YAML::Node profiles = emu["fault_profiles"];
  YAML::Node kept(YAML::NodeType::Sequence);
  if (profiles && profiles.IsSequence()) {
    for (const auto& p : profiles) {
      if (p["name"] && p["name"].as<std::string>() == kScenarioFaultProfile) continue;
      kept.push_back(p);
    }
  }
  kept.push_back(profile);
  emu["fault_profiles"] = kept;
  emu["fault_profile"] = kScenarioFaultProfile;
  return root;
}

}  // namespace hgv::config
