#include "hgv/dds/fault_messages.h"

#include <cmath>
#include <stdexcept>

namespace hgv::dds {

namespace {

constexpr double kMaxWireBiasRad = 3.141592653589793;

msg::FaultRamp ToMessage(const actuator::PiecewiseRamp& r) {
  msg::FaultRamp m;
  m.before(r.before);
  m.start_value(r.start_value);
  m.end_value(r.end_value);
  m.t_start_s(r.t_start_s);
  m.t_end_s(r.t_end_s);
  return m;
}

actuator::PiecewiseRamp FromMessage(const msg::FaultRamp& m) {
  return {m.before(), m.start_value(), m.end_value(), m.t_start_s(), m.t_end_s()};
}

// A fault from the wire must keep a finite command finite: the scenario's own bounds (the
// config's fault reader), which every fault the launcher sends meets. The command-path injector
// alone accepts any finite gain > 0 and bias, and a gain of 1e300 turned a 0.1 rad command into
// inf (found by the dds_samples fuzz target).
std::string CheckWireFault(const actuator::SurfaceFault& f) {
  if (f.mode != actuator::FaultMode::kGainBias) return "";
  for (double g : {f.gain.before, f.gain.start_value, f.gain.end_value}) {
    if (!(g > 0.0 && g <= 1.0)) return "gain: lambda must lie in (0, 1] (eq. 14)";
  }
  for (double b : {f.bias_rad.before, f.bias_rad.start_value, f.bias_rad.end_value}) {
    if (!(std::fabs(b) <= kMaxWireBiasRad)) return "bias: |rho| must be <= pi rad";
  }
  return "";
}

}  // namespace

msg::FaultSpec ToMessage(const actuator::SurfaceFault& f) {
  msg::FaultSpec m;
  m.mode(static_cast<std::uint8_t>(f.mode));
  m.gain(ToMessage(f.gain));
  m.bias_rad(ToMessage(f.bias_rad));
  m.t_start_s(f.t_start_s);
  m.stuck_at_given_position(f.stuck_at_given_position);
  m.stuck_position_rad(f.stuck_position_rad);
  m.floating_time_constant_s(f.floating_time_constant_s);
  return m;
}

actuator::SurfaceFault FromMessage(const msg::FaultSpec& m) {
  if (m.mode() > static_cast<std::uint8_t>(actuator::FaultMode::kFloating)) {
    throw std::invalid_argument("fault.mode " + std::to_string(m.mode()) +
                                " is not 0 none, 1 gain/bias, 2 stuck or 3 floating");
  }
  actuator::SurfaceFault f;
  f.mode = static_cast<actuator::FaultMode>(m.mode());
  f.gain = FromMessage(m.gain());
  f.bias_rad = FromMessage(m.bias_rad());
  f.t_start_s = m.t_start_s();
  f.stuck_at_given_position = m.stuck_at_given_position();
  f.stuck_position_rad = m.stuck_position_rad();
  f.floating_time_constant_s = m.floating_time_constant_s();
  return f;
}

msg::FaultAck ApplyFaultCommand(const msg::FaultCommand& command,
                                actuator::CommandFaultInjector& injector,
                                const std::string& injector_name) {
  msg::FaultAck ack;
  ack.command_id(command.command_id());
  ack.surface(command.surface());
  ack.injector(injector_name);
  std::string reason;
  if (command.surface() > 2) {
    reason = "surface " + std::to_string(command.surface()) + " is not 0, 1 or 2";
  } else {
    try {
      const actuator::SurfaceFault fault = FromMessage(command.fault());
      reason = CheckWireFault(fault);
      if (reason.empty()) reason = injector.Set(command.surface(), fault);
    } catch (const std::invalid_argument& e) {
      reason = e.what();
    }
    ack.applied(ToMessage(injector.fault(command.surface())));
  }
  ack.accepted(reason.empty());
  ack.reason(reason.substr(0, 128));
  return ack;
}

const char* FaultModeName(actuator::FaultMode mode) {
  return actuator::FaultModeName(mode);
}

}  // namespace hgv::dds
