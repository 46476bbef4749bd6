#include "hgv/actuator/servo_model.h"

#include <algorithm>
#include <cmath>

namespace hgv::actuator {

ServoStepResult ServoStep(const ServoState& state, double reference_rad, const ServoParams& params,
                          double dt_s) {
  // Exact zero-order-hold discretisation of x' = w (ref - x): x+ = ref + (x - ref) e^{-w dt}.
  const double decay = std::exp(-params.bandwidth_radps * dt_s);
  const double unlimited_next = reference_rad + (state.position_rad - reference_rad) * decay;

  double delta = unlimited_next - state.position_rad;
  const double max_delta = params.rate_limit_radps * dt_s;
  const bool rate_limited = std::abs(delta) > max_delta;
  if (rate_limited) delta = std::copysign(max_delta, delta);

  double next = state.position_rad + delta;
  const bool position_limited = std::abs(next) > params.position_limit_rad;
  if (position_limited) next = std::copysign(params.position_limit_rad, next);

  ServoStepResult result;
  result.state.position_rad = next;
  result.state.rate_radps = dt_s > 0.0 ? (next - state.position_rad) / dt_s : 0.0;
  result.position_limited = position_limited;
  result.rate_limited = rate_limited;
  return result;
}

ActuatorSet::ActuatorSet(const ServoParams& params, const std::array<SurfaceFault, 3>& faults)
    : params_(params), faults_(faults) {
  for (int i = 0; i < 3; ++i) applied_[i] = Evaluate(faults_[i], 0.0);
}

void ActuatorSet::Reset(const Eigen::Vector3d& positions_rad) {
  for (int i = 0; i < 3; ++i) {
    states_[i] = ServoState{positions_rad[i], 0.0};
    saturation_[i] = SaturationRecord{};
    frozen_[i] = false;
    applied_[i] = Evaluate(faults_[i], 0.0);
  }
}

Eigen::Vector3d ActuatorSet::positions_rad() const {
  return {states_[0].position_rad, states_[1].position_rad, states_[2].position_rad};
}

Eigen::Vector3d ActuatorSet::Step(const Eigen::Vector3d& command_rad, double t_s, double dt_s) {
  for (int i = 0; i < 3; ++i) {
    const SurfaceFault& fault = faults_[i];
    applied_[i] = Evaluate(fault, t_s);
    // A non-finite command is not a deflection: the servo holds its position instead.
    const double command = std::isfinite(command_rad[i]) ? command_rad[i] : states_[i].position_rad;

    if (fault.mode == FaultMode::kStuck && applied_[i].active) {
      if (!frozen_[i]) {
        frozen_[i] = true;
        frozen_position_rad_[i] =
            fault.stuck_at_given_position ? fault.stuck_position_rad : states_[i].position_rad;
      }
      states_[i] = ServoState{frozen_position_rad_[i], 0.0};
      continue;
    }

    double reference = FaultyReference(fault, command, t_s);
    ServoParams params = params_;
    if (fault.mode == FaultMode::kFloating && applied_[i].active) {
      // Unpowered surface: trails towards zero hinge moment, which we take as 0 deflection.
      reference = 0.0;
      params.bandwidth_radps = 1.0 / fault.floating_time_constant_s;
    }
    const ServoStepResult r = ServoStep(states_[i], reference, params, dt_s);
    states_[i] = r.state;
    SaturationRecord& sat = saturation_[i];
    if (r.position_limited) sat.position_limited_s += dt_s;
    if (r.rate_limited) sat.rate_limited_s += dt_s;
    if ((r.position_limited || r.rate_limited) && sat.first_saturation_s < 0.0) {
      sat.first_saturation_s = t_s;
    }
  }
  return positions_rad();
}

}  // namespace hgv::actuator
