#include "hgv/loop/controller_stepper.h"

namespace hgv::loop {

control::ControllerGains ControllerStepper::GainsFor(control::ControllerGains gains,
                                                     bench::ControllerKind kind) {
  gains.use_observer = kind == bench::ControllerKind::kProposed;
  return gains;
}

ControllerStepper::ControllerStepper(const ControllerParams& params, bench::ControllerKind kind)
    : dt_s_(params.control_period_s),
      controller_(GainsFor(params.gains, kind), params.vehicle, params.aero_validity),
      reference_(params.reference) {}

const control::ControllerOutput& ControllerStepper::Step(std::uint64_t k,
                                                         const plant::Measurement& m) {
  const double t = k * dt_s_;
  const control::Reference& r = reference_.current();
  const control::ControllerInput input{m.attitude_rad, m.body_rates_radps, m.air_data, r};
  const control::ControllerOutput& out = controller_.Step(input, dt_s_);
  x1d_rad_ = r.x1d;
  reference_.Step(t, dt_s_);
  return out;
}

}  // namespace hgv::loop
