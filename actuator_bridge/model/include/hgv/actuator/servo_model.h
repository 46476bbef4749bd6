#pragma once
// Hydraulic servo loop of each surface: first-order 40/(s+40) (section V.B(3)) with position and
// rate limits (NOTES.md defaults +-30 deg, +-200 deg/s), driven by the faulty reference of eq.
// (14).

#include <array>

#include <Eigen/Core>

#include "hgv/actuator/fault_profile.h"
#include "hgv/units.h"

namespace hgv::actuator {

struct ServoParams {
  double bandwidth_radps = 40.0;  // pole of 40/(s+40)
  double position_limit_rad = 30.0 * kDegToRad;
  double rate_limit_radps = 200.0 * kDegToRad;
};

// Value type: one surface's servo state.
struct ServoState {
  double position_rad = 0.0;
  double rate_radps = 0.0;  // rate over the last step
};

// How long each limit was active (for the saturation report).
struct SaturationRecord {
  double position_limited_s = 0.0;
  double rate_limited_s = 0.0;
  double first_saturation_s = -1.0;  // -1: never
};

// One step of the servo loop: exact discretisation of the 40/(s+40) lag over dt_s towards
// reference_rad, then the rate limit, then the position limit. Pure function.
struct ServoStepResult {
  ServoState state;
  bool position_limited;
  bool rate_limited;
};
ServoStepResult ServoStep(const ServoState& state, double reference_rad, const ServoParams& params,
                          double dt_s);

// Three surfaces [aileron, elevator, rudder] with their faults and saturation record.
class ActuatorSet {
 public:
  ActuatorSet(const ServoParams& params, const std::array<SurfaceFault, 3>& faults);

  // Advance from t_s to t_s + dt_s with commanded deflections u (rad); returns positions (rad).
  Eigen::Vector3d Step(const Eigen::Vector3d& command_rad, double t_s, double dt_s);

  Eigen::Vector3d positions_rad() const;
  const std::array<SaturationRecord, 3>& saturation() const { return saturation_; }
  const std::array<AppliedFault, 3>& applied_faults() const { return applied_; }
  // Changing faults while running (the emulator's fault command).
  void SetFault(int surface, const SurfaceFault& fault) { faults_[surface] = fault; }
  void Reset(const Eigen::Vector3d& positions_rad);

 private:
  ServoParams params_;
  std::array<SurfaceFault, 3> faults_;
  std::array<ServoState, 3> states_{};
  std::array<SaturationRecord, 3> saturation_{};
  std::array<AppliedFault, 3> applied_{};
  std::array<double, 3> frozen_position_rad_{};
  std::array<bool, 3> frozen_{};
};

}  // namespace hgv::actuator
