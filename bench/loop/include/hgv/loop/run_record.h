#pragma once
// The record of one closed-loop run, built the same way by the model-in-the-loop runner and by the
// launcher's recorder (which joins the plant's true state and the controller's estimates over
// DDS): sigma_i of eq. (44) on the true (noise-free) tracking error x1 - x1d, the aero-fit clamp
// count, the actuator saturation and the decimated time histories.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hgv/actuator/fault_profile.h"
#include "hgv/actuator/servo_model.h"
#include "hgv/controller/nominal_model.h"
#include "hgv/loop/controller_kind.h"
#include "hgv/loop/run_metrics.h"
#include "hgv/plant/hgv_model.h"
#include "hgv/plant/state.h"

namespace hgv::bench {

// One recorded instant. Angles in radians (converted to degrees by the writers).
struct HistorySample {
  double t_s;
  Eigen::Vector3d x1_true, x1_ref, x1_measured;
  Eigen::Vector3d body_rates_radps;
  Eigen::Vector3d command_rad, deflection_rad;
  Eigen::Vector3d delta1_hat, delta1_true, delta3_hat, delta3_true;
  Eigen::Vector3d sliding_S;
  std::array<double, 3> fault_gain, fault_bias_rad;
  double altitude_m, V_mps, mach, dynamic_pressure_Pa;
};

// How well z2, z4 track the true Delta_1, Delta_3 (DeltaTruth), per channel [mu, alpha, beta], on
// the history instants (every history period, recorded or not). For the baseline (z = 0) this is
// the RMS of Delta itself.
struct ObserverQuality {
  std::array<double, 3> z2_rms_error_radps{};   // z2 - Delta_1
  std::array<double, 3> z4_rms_error_radps2{};  // z4 - Delta_3
  long samples = 0;
};

// The commands' chatter per surface [aileron, elevator, rudder] and the servos' rate-limited share.
struct CommandEffort {
  std::array<double, 3> chatter_rms_deg{};        // RMS of u_k - u_{k-1}, deg per control period
  std::array<double, 3> total_variation_degps{};  // sum |u_k - u_{k-1}| / run time
  std::array<double, 3> rate_limited_fraction{};  // rate-limited time / run time
};

struct RunResult {
  ControllerKind controller;
  std::array<double, 3> sigma_deg{};  // eq. (44): [mu, alpha, beta]
  std::array<actuator::SaturationRecord, 3> saturation{};
  bool diverged = false;  // state left the model's envelope; sigma then covers up to there
  double diverged_at_s = -1.0;
  std::string diverged_reason;  // the envelope limit broken (EnvelopeViolation), "" if none
  double simulated_s = 0.0;
  std::uint64_t control_steps = 0;
  std::uint32_t non_finite_replaced = 0;
  std::uint64_t aero_clamped_steps = 0;  // control steps in which the aero fits clamped an input
  ObserverQuality observer;
  CommandEffort effort;
  std::vector<HistorySample> history;
};

}  // namespace hgv::bench

namespace hgv::loop {

// Delta_1 and Delta_3 "as the observers see them", for the histories and plots: what the
// controller's own nominal model (control::NominalModel, the functions its law uses) does not
// explain of the true motion, at the true state and air data:
//   Delta_1 = x1_dot_true - g1 x2                                       (16)
//   Delta_3 = g1 x2_dot_true + dg1/dt x2 - (dg1/dt x2 + g1 f2) - g1 g2 u  (17)-(18)
// i.e. model mismatch, actuator faults and the actuator lag (d differs from u) together.
class DeltaTruth {
 public:
  // truth: the model the plant flies; nominal: the vehicle the controller knows.
  DeltaTruth(const plant::HgvModel& truth, const plant::VehicleParams& nominal,
             const plant::AeroValidity& validity);
  struct Deltas {
    Eigen::Vector3d delta1, delta3;
  };
  Deltas Evaluate(const plant::StateVector& x, const Eigen::Vector3d& deflection_rad,
                  const Eigen::Vector3d& command_rad) const;

 private:
  const plant::HgvModel& truth_;
  control::NominalModel nominal_;
};

// What one control step shows, wherever it was measured (in process, or joined from DDS).
struct StepSignals {
  double t_s = 0.0;
  plant::StateVector x;  // true state x_k
  Eigen::Vector3d x1d_rad, x1_measured_rad, command_rad, deflection_rad;
  Eigen::Vector3d delta1_hat, delta3_hat, sliding_S;
  std::array<actuator::AppliedFault, 3> fault{};  // as the servos applied it over the last step
};

// The saturation record measured from the positions alone (the servos are on the other side of
// CAN): step k's positions acted over step k-1, so |d| at the limit is position-limited and
// |d_k - d_{k-1}| / dt at the limit is rate-limited, each within half of the positions'
// resolution per surface (the CAN scaling's deflection per bit; 0 when they are not quantized).
class MeasuredSaturation {
 public:
  MeasuredSaturation(const actuator::ServoParams& servo, double control_period_s,
                     const std::array<double, 3>& position_resolution_rad);
  void Add(std::uint64_t k, const Eigen::Vector3d& deflection_rad);
  const std::array<actuator::SaturationRecord, 3>& record() const { return record_; }

 private:
  actuator::ServoParams servo_;
  double dt_s_;
  std::array<double, 3> half_step_rad_;
  Eigen::Vector3d previous_rad_ = Eigen::Vector3d::Zero();
  std::array<actuator::SaturationRecord, 3> record_{};
};

struct RecordParams {
  double control_period_s = 0.001;
  double history_period_s = 0.01;  // decimation of the recorded time histories
  bool record_history = true;
};

// Accumulates the steps in order into a RunResult.
class RunRecorder {
 public:
  RunRecorder(bench::ControllerKind kind, const RecordParams& params, std::uint64_t planned_steps);

  // Every control step, in order: its term of eq. (44), its command (chatter) and its counters.
  void AddStep(const Eigen::Vector3d& x1_true_rad, const Eigen::Vector3d& x1d_rad,
               const Eigen::Vector3d& command_rad, bool aero_clamped,
               std::uint32_t non_finite_replaced);
  // Whether step k is a history instant (then call AddSample): every history period, whether the
  // history is recorded or not, since the observer-quality figures are sampled there.
  bool SampleDue(std::uint64_t k) const { return static_cast<long>(k) % record_every_ == 0; }
  // The observer errors at this instant, and the history sample when the history is recorded.
  void AddSample(const StepSignals& s, const plant::HgvModel& truth, const DeltaTruth& deltas);

  std::uint64_t control_steps() const { return result_.control_steps; }
  // The record so far, with the saturation and the end of the run as the caller saw them.
  bench::RunResult Result(const std::array<actuator::SaturationRecord, 3>& saturation,
                          bool diverged, double diverged_at_s) const;

 private:
  RecordParams params_;
  long record_every_;
  bench::SigmaAccumulator sigma_;
  bench::RmsErrorAccumulator z2_error_, z4_error_;
  bench::ChatterAccumulator chatter_;
  bench::RunResult result_;
};

}  // namespace hgv::loop
