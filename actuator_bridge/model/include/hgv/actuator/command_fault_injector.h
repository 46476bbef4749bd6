#pragma once
// Fault injection on the command path, for servos that cannot fault themselves (real actuators):
// the surface command is replaced before it reaches the servo.
// - gain/bias: u_F = lambda(t) u + rho(t), eq. (14). The servo's own loop 40/(s+40) then acts on
//   u_F exactly as the model-in-the-loop ActuatorSet does, limits included.
// - stuck (where it is): from t_start the command is the surface's position measured at t_start.
//   A position servo commanded to where it stands stays there: x+ = r + (x - r) e^{-w dt} = x for
//   r = x, so the surface is as frozen as ActuatorSet's stuck surface (up to the measurement's
//   resolution, 0.01 deg on CAN).
// Refused, with the reason: stuck at a given position (the servo would travel there with its own
// dynamics, not be there at once) and floating (an unpowered surface trails with its own time
// constant, which no command reproduces without a model of the servo).
// Off unless configured: a new injector applies nothing.

#include <array>
#include <string>

#include "hgv/actuator/fault_profile.h"

namespace hgv::actuator {

// "" if `fault` can be applied on the command path, else why not (names the field).
std::string CheckCommandPathFault(const SurfaceFault& fault);

class CommandFaultInjector {
 public:
  // Applies `fault` to `surface` (0 aileron, 1 elevator, 2 rudder) from now on. Returns "" when
  // accepted, else the reason; a refused fault leaves the surface as it was.
  std::string Set(int surface, const SurfaceFault& fault);
  const SurfaceFault& fault(int surface) const { return faults_[surface]; }

  // The command to send at simulated time t_s, given the surfaces' positions measured at t_s
  // (used by a stuck fault when it starts). A non-finite command passes unchanged, except on a
  // stuck surface: what to do with it is the caller's (the bridge holds the servo).
  std::array<double, 3> Apply(const std::array<double, 3>& command_rad, double t_s,
                              const std::array<double, 3>& position_rad);

  // What is applied at t_s (the acknowledgement of PX4 style).
  std::array<AppliedFault, 3> Applied(double t_s) const;

 private:
  std::array<SurfaceFault, 3> faults_{};
  std::array<bool, 3> frozen_{};
  std::array<double, 3> frozen_position_rad_{};
};

}  // namespace hgv::actuator
