#pragma once
// The controller side of one control step, as the model-in-the-loop runner and the controller
// participant both run it: r_k from the reference generator (filtered steps, section V.A), then
//   u_k = controller(m_k, r_k)
// by the fault-tolerant law (29)-(30) with the observers (21)-(22) for the proposed controller,
// without them for the baseline; then the generator advances to r_{k+1}. Allocates nothing.

#include <cstdint>

#include <Eigen/Core>

#include "hgv/controller/ftc_controller.h"
#include "hgv/controller/gains.h"
#include "hgv/controller/reference_generator.h"
#include "hgv/loop/controller_kind.h"
#include "hgv/plant/aerodynamics.h"
#include "hgv/plant/measurement.h"
#include "hgv/plant/vehicle_params.h"

namespace hgv::loop {

// Parameters of the controller side (value type).
struct ControllerParams {
  control::ControllerGains gains;  // use_observer is set from the kind
  plant::VehicleParams vehicle;    // nominal: what the controller knows
  plant::AeroValidity aero_validity;
  control::ReferenceProfile reference;
  double control_period_s = 0.001;
};

class ControllerStepper {
 public:
  // Throws std::invalid_argument on bad gains (FtcController).
  ControllerStepper(const ControllerParams& params, bench::ControllerKind kind);

  // Step k (at t_k = k dt) from the measurement m_k: u_k and the estimates. x1d() is then r_k.
  const control::ControllerOutput& Step(std::uint64_t k, const plant::Measurement& m);
  // The reference x1d of the last step.
  const Eigen::Vector3d& x1d() const { return x1d_rad_; }

 private:
  static control::ControllerGains GainsFor(control::ControllerGains gains,
                                           bench::ControllerKind kind);

  double dt_s_;
  control::FtcController controller_;
  control::ReferenceGenerator reference_;
  Eigen::Vector3d x1d_rad_ = Eigen::Vector3d::Zero();
};

}  // namespace hgv::loop
