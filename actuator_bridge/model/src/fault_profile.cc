#include "hgv/actuator/fault_profile.h"

#include <cmath>

#include "hgv/name_table.h"
#include "hgv/units.h"

namespace hgv::actuator {

namespace {

// Surface indices as an enum only for the table; every array here is indexed by the int.
enum class SurfaceIndex : int { kAileron = 0, kElevator = 1, kRudder = 2 };
constexpr std::array<NamedValue<SurfaceIndex>, 3> kSurfaceNames{{
    {SurfaceIndex::kAileron, "aileron"},
    {SurfaceIndex::kElevator, "elevator"},
    {SurfaceIndex::kRudder, "rudder"},
}};

constexpr std::array<NamedValue<FaultMode>, 4> kFaultModeNames{{
    {FaultMode::kNone, "none"},
    {FaultMode::kGainBias, "gain_bias"},
    {FaultMode::kStuck, "stuck"},
    {FaultMode::kFloating, "floating"},
}};

}  // namespace

const char* SurfaceName(int surface) {
  return NameIn(kSurfaceNames, static_cast<SurfaceIndex>(surface));
}

std::optional<int> ParseSurface(std::string_view name) {
  const std::optional<SurfaceIndex> surface = ParseIn(kSurfaceNames, name);
  if (!surface) return std::nullopt;
  return static_cast<int>(*surface);
}

const char* FaultModeName(FaultMode mode) {
  return NameIn(kFaultModeNames, mode, "invalid");
}

std::optional<FaultMode> ParseFaultMode(std::string_view name) {
  return ParseIn(kFaultModeNames, name);
}

double PiecewiseRamp::At(double t_s) const {
  if (t_s < t_start_s) return before;
  if (t_s >= t_end_s) return end_value;
  // t_start_s <= t_s < t_end_s, so t_end_s > t_start_s here.
  const double fraction = (t_s - t_start_s) / (t_end_s - t_start_s);
  return start_value + fraction * (end_value - start_value);
}

AppliedFault Evaluate(const SurfaceFault& fault, double t_s) {
  switch (fault.mode) {
    case FaultMode::kNone:
      return {FaultMode::kNone, 1.0, 0.0, false};
    case FaultMode::kGainBias: {
      const double gain = fault.gain.At(t_s);
      const double bias_rad = fault.bias_rad.At(t_s);
      return {FaultMode::kGainBias, gain, bias_rad, gain != 1.0 || bias_rad != 0.0};
    }
    case FaultMode::kStuck:
    case FaultMode::kFloating:
      return {fault.mode, 1.0, 0.0, t_s >= fault.t_start_s};
  }
  return {FaultMode::kNone, 1.0, 0.0, false};
}

double FaultyReference(const SurfaceFault& fault, double command_rad, double t_s) {
  const AppliedFault applied = Evaluate(fault, t_s);
  if (fault.mode != FaultMode::kGainBias) return command_rad;
  return applied.gain * command_rad + applied.bias_rad;
}

std::array<SurfaceFault, 3> PaperFaults() {
  // Eqs. (41)-(43): jump at 4 s, linear until 9 s, hold. rho in degrees (NOTES.md item 10).
  auto make = [](double gain_start, double gain_end, double bias_start_deg, double bias_end_deg) {
    SurfaceFault f;
    f.mode = FaultMode::kGainBias;
    f.gain = PiecewiseRamp{1.0, gain_start, gain_end, 4.0, 9.0};
    f.bias_rad = PiecewiseRamp{0.0, bias_start_deg * kDegToRad, bias_end_deg * kDegToRad, 4.0, 9.0};
    return f;
  };
  return {make(0.7, 0.4, 5.0, 9.0), make(0.7, 0.5, -9.0, 9.0), make(0.7, 0.5, 9.0, -10.0)};
}

}  // namespace hgv::actuator
