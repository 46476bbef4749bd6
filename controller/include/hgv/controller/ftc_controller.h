#pragma once
// The paper's fault-tolerant controller: fixed-time sliding-mode observers (21)-(22) estimating
// Delta_1 and Delta_3, the integral terminal sliding manifold (29) and the law (30). All vector
// operations use the Euclidean norm of the 3-vector (NOTES.md item 8), with x/||x|| = 0 at x = 0.
// The controller knows the nominal model only (NOTES.md item 12).

#include <cstdint>

#include <Eigen/Core>

#include "hgv/controller/fixed_time_differentiator.h"
#include "hgv/controller/fixed_time_observer.h"
#include "hgv/controller/gains.h"
#include "hgv/controller/nominal_model.h"
#include "hgv/controller/reference_generator.h"
#include "hgv/controller/terminal_sliding_mode.h"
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
  std::uint32_t singular_b_held = 0;  // cumulative count of steps where b was near-singular and
                                      // the last command was kept
};

class FtcController {
 public:
  // Throws std::invalid_argument (ValidateGains) on bad gains.
  FtcController(const ControllerGains& gains, const plant::VehicleParams& nominal,
                const plant::AeroValidity& validity = {});

  // One control period of length dt_s: observers and the integral of (29) by explicit Euler.
  // The observers first advance over the period that has just elapsed (from the previous sample,
  // with the command applied since), then the command for the coming period is computed.
  // Non-finite inputs (and V <= 0, Q < 0) are replaced component-wise by the last good value (zero,
  // or zero dynamic pressure, before any), a non-finite command by the last good command; each
  // replacement is counted. A near-singular b keeps the last command. Throws
  // std::invalid_argument if dt_s is not positive and finite. Allocates nothing.
  const ControllerOutput& Step(const ControllerInput& input, double dt_s);

  // Nominal-model terms, exposed for tests against the paper's equations.
  static Eigen::Matrix3d G1(double alpha_rad, double beta_rad);           // eq. (9)
  Eigen::Matrix3d G2(const plant::AirData& air, double alpha_rad) const;  // eq. (13)

  const ControllerGains& gains() const { return gains_; }
  const ControllerOutput& output() const { return out_; }
  const NominalModel& model() const { return model_; }
  // z1 and z3 of (21)-(22) (the observers' copies of y1 and y2) at the last sample.
  const Eigen::Vector3d& z1() const { return observer1_.s_hat(); }
  const Eigen::Vector3d& z3() const { return observer2_.s_hat(); }
  // Back to the state before the first Step (counters included).
  void Reset();

 private:
  // Copies input into in_, replacing bad components by the last good ones.
  void Sanitise(const ControllerInput& input);
  Eigen::Vector3d Dz2Estimate(const Eigen::Vector3d& z2, const Eigen::Vector3d& z2_rate,
                              double dt_s);
  void Initialise(const Eigen::Vector3d& y1, const Eigen::Vector3d& y2);
  // Observers from the previous sample to this one (the period that has just elapsed).
  void AdvanceObservers(const Eigen::Vector3d& y1, const Eigen::Vector3d& y2);
  Eigen::Vector3d SolveCommand(const Eigen::Matrix3d& b, const Eigen::Vector3d& v);

  ControllerGains gains_;
  NominalModel model_;
  TerminalSlidingMode law_;  // (29)-(30)
  ControllerOutput out_;
  FixedTimeObserver observer1_;  // (21): Delta_1, z2
  FixedTimeObserver observer2_;  // (22): Delta_3, z4
  FixedTimeDifferentiator differentiator_;
  Eigen::Vector3d prev_z2_ = Eigen::Vector3d::Zero(), filtered_dz2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_command_ = Eigen::Vector3d::Zero();
  // The previous sample: y1, y2, a + b u applied over the period since, and its length.
  Eigen::Vector3d prev_y1_ = Eigen::Vector3d::Zero(), prev_y2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_known2_ = Eigen::Vector3d::Zero();
  double prev_dt_s_ = 0.0;
  ControllerInput in_{};         // this step's sanitised input
  ControllerInput last_good_{};  // last good value of every input component
  bool initialized_ = false;
};

}  // namespace hgv::control
