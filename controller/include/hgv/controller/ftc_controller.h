#pragma once
// The paper's fault-tolerant controller: fixed-time sliding-mode observers (21)-(22) estimating
// Delta_1 and Delta_3, the integral terminal sliding manifold (29) and the law (30). All vector
// operations use the Euclidean norm of the 3-vector (NOTES.md item 8), with x/||x|| = 0 at x = 0.
// The controller knows the nominal model only (NOTES.md item 12).

#include <cstdint>

#include <Eigen/Core>

#include "hgv/controller/gains.h"
#include "hgv/controller/reference_generator.h"
#include "hgv/plant/aerodynamics.h"
#include "hgv/plant/hgv_model.h"
#include "hgv/plant/vehicle_params.h"

namespace hgv::control {

// What the controller reads each step: the measurement (possibly noisy) and the reference.
struct ControllerInput {
  Eigen::Vector3d attitude_rad;      // x1 = [mu, alpha, beta] measured
  Eigen::Vector3d body_rates_radps;  // x2 = [p, q, r] measured
  plant::AirData air_data;           // measured dynamic pressure, Mach, V, gamma
  Reference reference;
};

// What it reports besides the command (for plots, the DDS observer topic, and tests).
struct ControllerOutput {
  Eigen::Vector3d command_rad = Eigen::Vector3d::Zero();  // u = [da, de, dr], before any limit
  Eigen::Vector3d delta1_hat = Eigen::Vector3d::Zero();   // z2
  Eigen::Vector3d delta3_hat = Eigen::Vector3d::Zero();   // z4
  Eigen::Vector3d dz2_dt = Eigen::Vector3d::Zero();
  Eigen::Vector3d sliding_S = Eigen::Vector3d::Zero();
  Eigen::Vector3d y1 = Eigen::Vector3d::Zero();  // tracking error x1 - x1d
  std::uint32_t non_finite_replaced = 0;         // cumulative count of non-finite values replaced
};

class FtcController {
 public:
  // Throws std::invalid_argument (ValidateGains) on bad gains.
  FtcController(const ControllerGains& gains, const plant::VehicleParams& nominal,
                const plant::AeroValidity& validity = {});

  // One control period of length dt_s: observers and the integral of (29) by explicit Euler.
  // Non-finite inputs or outputs are replaced with safe values (last good / zero) and counted.
  // Allocates nothing.
  const ControllerOutput& Step(const ControllerInput& input, double dt_s);

  // Nominal-model terms, exposed for tests against the paper's equations.
  static Eigen::Matrix3d G1(double alpha_rad, double beta_rad);  // eq. (9)
  Eigen::Matrix3d G2(const plant::AirData& air, double alpha_rad) const;  // eq. (13)

  const ControllerGains& gains() const { return gains_; }
  const ControllerOutput& output() const { return out_; }
  void Reset();

 private:
  ControllerGains gains_;
  plant::VehicleParams nominal_;
  plant::AeroValidity validity_;
  ControllerOutput out_;
  // Observer states z1..z4, integral of (29), differentiator states, last good values.
  Eigen::Vector3d z1_, z2_, z3_, z4_, integral_;
  Eigen::Vector3d diff_w0_, diff_w1_, prev_z2_, filtered_dz2_;
  Eigen::Vector3d last_command_;
  bool initialized_ = false;
};

}  // namespace hgv::control
