#pragma once
// Fault injection on the command path, for servos that cannot fault themselves (real actuators):
// the surface command is replaced by the faulty reference of eq. (14), u_F = lambda(t) u + rho(t),
// before it reaches the servo. The servo's own loop 40/(s+40) then acts on u_F exactly as the
// model-in-the-loop ActuatorSet does, so both places of injection give the same positions for
// gain/bias faults. Stuck and floating surfaces are servo failures (the surface, not the command,
// misbehaves): they cannot be injected here and are refused with the reason.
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

  // u_F at simulated time t_s. A non-finite command passes unchanged: what to do with it is the
  // caller's (the bridge holds the servo), a fault must not turn it into a number.
  std::array<double, 3> Apply(const std::array<double, 3>& command_rad, double t_s) const;

  // What is applied at t_s (the acknowledgement of PX4 style).
  std::array<AppliedFault, 3> Applied(double t_s) const;

 private:
  std::array<SurfaceFault, 3> faults_{};
};

}  // namespace hgv::actuator
