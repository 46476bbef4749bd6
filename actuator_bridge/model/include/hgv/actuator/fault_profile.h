#pragma once
// Actuator faults, eq. (14): u_F = Lambda u + rho, with time-varying profiles like (41)-(43), and
// the stuck and floating failure modes. Fault injection is its own component, off unless
// configured.

#include <array>
#include <optional>
#include <string_view>

namespace hgv::actuator {

// The surfaces in the order of every array here: 0 aileron, 1 elevator, 2 rudder (the config's and
// the reports' names); "unknown" for any other index. ParseSurface is the inverse (std::nullopt
// for any other word).
const char* SurfaceName(int surface);
std::optional<int> ParseSurface(std::string_view name);

// A scalar that holds `before` until t_start_s, jumps to `start_value` at t_start_s, ramps linearly
// to `end_value` at t_end_s and holds it. t_end_s == t_start_s is a step. Eqs. (41)-(43) are each
// one of these (e.g. lambda_1: before 1, start 0.7, end 0.4, 4 s .. 9 s).
struct PiecewiseRamp {
  double before = 0.0;
  double start_value = 0.0;
  double end_value = 0.0;
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double At(double t_s) const;
};

enum class FaultMode {
  kNone,      // healthy: u_F = u
  kGainBias,  // u_F = lambda(t) u + rho(t)
  kStuck,     // from t_start_s the surface stays where it is (or at stuck_position_rad if set)
  kFloating,  // from t_start_s the servo no longer drives the surface; it trails to 0 with the
              // floating time constant, whatever is commanded
};

// "none", "gain_bias", "stuck", "floating" (the config's words); "invalid" for any other value.
// ParseFaultMode is the inverse (std::nullopt for any other word).
const char* FaultModeName(FaultMode mode);
std::optional<FaultMode> ParseFaultMode(std::string_view name);

struct SurfaceFault {
  FaultMode mode = FaultMode::kNone;
  PiecewiseRamp gain{1.0, 1.0, 1.0, 0.0, 0.0};  // lambda, dimensionless
  PiecewiseRamp bias_rad{};                     // rho, radians (config gives degrees)
  double t_start_s = 0.0;                       // for kStuck / kFloating
  bool stuck_at_given_position = false;
  double stuck_position_rad = 0.0;
  double floating_time_constant_s = 0.5;
};

// What the fault component applied at a given time: the acknowledgement (PX4 style).
struct AppliedFault {
  FaultMode mode;
  double gain;
  double bias_rad;
  bool active;  // anything other than healthy behaviour right now
};

AppliedFault Evaluate(const SurfaceFault& fault, double t_s);

// The faulty reference u_F of eq. (14) for one surface (kGainBias, kNone); for kStuck/kFloating
// the command is irrelevant and the servo handles it.
double FaultyReference(const SurfaceFault& fault, double command_rad, double t_s);

// Eqs. (41)-(43) of the paper with rho given in degrees, converted to radians.
std::array<SurfaceFault, 3> PaperFaults();

}  // namespace hgv::actuator
