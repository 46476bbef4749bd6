#include "hgv/actuator/command_fault_injector.h"

#include <cmath>

namespace hgv::actuator {

namespace {

std::string CheckRamp(const PiecewiseRamp& r, const std::string& name) {
  for (double v : {r.before, r.start_value, r.end_value, r.t_start_s, r.t_end_s}) {
    if (!std::isfinite(v)) return name + ": a value is not finite";
  }
  if (r.t_end_s < r.t_start_s) return name + ": t_end_s is before t_start_s";
  return "";
}

}  // namespace

std::string CheckCommandPathFault(const SurfaceFault& fault) {
  switch (fault.mode) {
    case FaultMode::kNone:
      return "";
    case FaultMode::kGainBias: {
      std::string e = CheckRamp(fault.gain, "gain");
      if (e.empty()) e = CheckRamp(fault.bias_rad, "bias");
      if (!e.empty()) return e;
      // A gain of 0 or below is not a degraded actuator but a disconnected or reversed one.
      for (double g : {fault.gain.before, fault.gain.start_value, fault.gain.end_value}) {
        if (!(g > 0.0)) return "gain: lambda must be > 0";
      }
      return "";
    }
    case FaultMode::kStuck:
      if (!std::isfinite(fault.t_start_s)) return "t_start_s is not finite";
      if (fault.stuck_at_given_position) {
        return "mode stuck at a given position: on the command path the servo would travel there "
               "with its own dynamics (use the servo emulator's injection)";
      }
      return "";
    case FaultMode::kFloating:
      return "mode floating is a servo failure: the command path cannot unpower the surface (use "
             "the servo emulator's injection)";
  }
  return "unknown mode";
}

std::string CommandFaultInjector::Set(int surface, const SurfaceFault& fault) {
  if (surface < 0 || surface >= 3) return "surface index out of range (0..2)";
  std::string reason = CheckCommandPathFault(fault);
  if (reason.empty()) {
    faults_[surface] = fault;
    frozen_[surface] = false;
  }
  return reason;
}

std::array<double, 3> CommandFaultInjector::Apply(const std::array<double, 3>& command_rad,
                                                  double t_s,
                                                  const std::array<double, 3>& position_rad) {
  std::array<double, 3> out = command_rad;
  for (int i = 0; i < 3; ++i) {
    const SurfaceFault& f = faults_[i];
    if (f.mode == FaultMode::kStuck && t_s >= f.t_start_s) {
      // The first stuck step freezes the surface where it was measured; a measurement that is
      // not a number cannot be a position to hold, so the command of that step is held instead.
      if (!frozen_[i]) {
        frozen_[i] = true;
        frozen_position_rad_[i] = std::isfinite(position_rad[i]) ? position_rad[i] : command_rad[i];
      }
      out[i] = frozen_position_rad_[i];
    } else if (std::isfinite(command_rad[i])) {
      out[i] = FaultyReference(f, command_rad[i], t_s);
    }
  }
  return out;
}

std::array<AppliedFault, 3> CommandFaultInjector::Applied(double t_s) const {
  return {Evaluate(faults_[0], t_s), Evaluate(faults_[1], t_s), Evaluate(faults_[2], t_s)};
}

}  // namespace hgv::actuator
