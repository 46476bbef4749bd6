#pragma once
// Plant state of eqs. (1)-(4): position, velocity, flight-path, attitude and body rates.

#include <Eigen/Core>

namespace hgv::plant {

// Index of each state in the 12-vector the integrator works on.
enum StateIndex : int {
  kX = 0,  // x_m, Earth-fixed north
  kY,      // y_m, Earth-fixed east
  kH,      // altitude H = -z, m
  kV,      // V_mps
  kGamma,  // flight-path angle, rad
  kChi,    // heading angle, rad
  kMu,     // bank angle, rad
  kAlpha,  // angle of attack, rad
  kBeta,   // sideslip, rad
  kP,      // roll rate, rad/s
  kQ,      // pitch rate, rad/s
  kR,      // yaw rate, rad/s
  kStateSize
};

using StateVector = Eigen::Matrix<double, kStateSize, 1>;

// Below this speed the model (its hypersonic aero fits) means nothing: the envelope's floor, for
// the loop's divergence check and the config's initial state alike.
inline constexpr double kEnvelopeMinSpeed_mps = 100.0;

// Value type: the true state of the vehicle.
struct PlantState {
  StateVector x = StateVector::Zero();

  double alpha_rad() const { return x[kAlpha]; }
  double beta_rad() const { return x[kBeta]; }
  Eigen::Vector3d attitude_rad() const { return x.segment<3>(kMu); }     // x1 = [mu, alpha, beta]
  Eigen::Vector3d body_rates_radps() const { return x.segment<3>(kP); }  // x2 = [p, q, r]
};

}  // namespace hgv::plant
