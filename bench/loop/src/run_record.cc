#include "hgv/loop/run_record.h"

#include <algorithm>
#include <cmath>

#include "hgv/controller/ftc_controller.h"

namespace hgv::loop {

DeltaTruth::DeltaTruth(const plant::HgvModel& truth, const plant::VehicleParams& nominal,
                       const plant::AeroValidity& validity)
    : truth_(truth), nominal_(nominal, validity) {}

DeltaTruth::Deltas DeltaTruth::Evaluate(const plant::StateVector& x,
                                        const Eigen::Vector3d& deflection_rad,
                                        const Eigen::Vector3d& command_rad) const {
  const plant::StateVector dx = truth_.Derivatives(x, deflection_rad);
  const Eigen::Vector3d x1 = x.segment<3>(plant::kMu), x2 = x.segment<3>(plant::kP);
  const Eigen::Vector3d x1_dot = dx.segment<3>(plant::kMu);
  const plant::AirData air = truth_.ComputeAirData(x);
  return {control::NominalModel::Delta1(x1, x2, x1_dot),
          nominal_.Delta3(x1, x2, air, x1_dot, dx.segment<3>(plant::kP), command_rad)};
}

MeasuredSaturation::MeasuredSaturation(const actuator::ServoParams& servo, double control_period_s,
                                       const std::array<double, 3>& position_resolution_rad)
    : servo_(servo), dt_s_(control_period_s) {
  for (int i = 0; i < 3; ++i) half_step_rad_[i] = 0.5 * position_resolution_rad[i];
}

void MeasuredSaturation::Add(std::uint64_t k, const Eigen::Vector3d& deflection_rad) {
  if (k > 0) {  // deflection of step k acted over step k-1: that is the servo's output then
    const double t = k * dt_s_;
    for (int i = 0; i < 3; ++i) {
      const bool pos = std::abs(deflection_rad[i]) >= servo_.position_limit_rad - half_step_rad_[i];
      const bool rate = std::abs(deflection_rad[i] - previous_rad_[i]) / dt_s_ >=
                        servo_.rate_limit_radps - 2.0 * half_step_rad_[i] / dt_s_;
      actuator::SaturationRecord& sat = record_[i];
      if (pos) sat.position_limited_s += dt_s_;
      if (rate) sat.rate_limited_s += dt_s_;
      if ((pos || rate) && sat.first_saturation_s < 0) sat.first_saturation_s = t - dt_s_;
    }
  }
  previous_rad_ = deflection_rad;
}

RunRecorder::RunRecorder(bench::ControllerKind kind, const RecordParams& params,
                         std::uint64_t planned_steps)
    : params_(params),
      record_every_(std::max(1L, std::lround(params.history_period_s / params.control_period_s))) {
  result_.controller = kind;
  if (params.record_history && planned_steps > 0) {
    result_.history.reserve(planned_steps / record_every_ + 2);
  }
}

void RunRecorder::AddStep(const Eigen::Vector3d& x1_true_rad, const Eigen::Vector3d& x1d_rad,
                          const Eigen::Vector3d& command_rad, bool aero_clamped,
                          std::uint32_t non_finite_replaced) {
  sigma_.Add(x1_true_rad - x1d_rad);
  chatter_.Add(command_rad);
  if (aero_clamped) ++result_.aero_clamped_steps;
  result_.non_finite_replaced = non_finite_replaced;
  ++result_.control_steps;
}

void RunRecorder::AddSample(const StepSignals& in, const plant::HgvModel& truth,
                            const DeltaTruth& deltas) {
  const DeltaTruth::Deltas truth_deltas = deltas.Evaluate(in.x, in.deflection_rad, in.command_rad);
  z2_error_.Add(in.delta1_hat, truth_deltas.delta1);
  z4_error_.Add(in.delta3_hat, truth_deltas.delta3);
  if (!params_.record_history) return;
  bench::HistorySample s;
  s.t_s = in.t_s;
  s.x1_true = in.x.segment<3>(plant::kMu);
  s.x1_ref = in.x1d_rad;
  s.x1_measured = in.x1_measured_rad;
  s.body_rates_radps = in.x.segment<3>(plant::kP);
  s.command_rad = in.command_rad;
  s.deflection_rad = in.deflection_rad;
  s.delta1_hat = in.delta1_hat;
  s.delta3_hat = in.delta3_hat;
  s.delta1_true = truth_deltas.delta1;
  s.delta3_true = truth_deltas.delta3;
  s.sliding_S = in.sliding_S;
  for (int i = 0; i < 3; ++i) {
    s.fault_gain[i] = in.fault[i].gain;
    s.fault_bias_rad[i] = in.fault[i].bias_rad;
  }
  const plant::AirData air = truth.ComputeAirData(in.x);
  s.altitude_m = in.x[plant::kH];
  s.V_mps = in.x[plant::kV];
  s.mach = air.mach;
  s.dynamic_pressure_Pa = air.dynamic_pressure_Pa;
  result_.history.push_back(s);
}

bench::RunResult RunRecorder::Result(const std::array<actuator::SaturationRecord, 3>& saturation,
                                     bool diverged, double diverged_at_s) const {
  bench::RunResult r = result_;
  r.sigma_deg = sigma_.SigmaDeg();
  r.saturation = saturation;
  r.simulated_s = r.control_steps * params_.control_period_s;
  r.observer = {z2_error_.Rms(), z4_error_.Rms(), z2_error_.samples()};
  r.effort.chatter_rms_deg = chatter_.RmsStepDeg();
  r.effort.total_variation_degps = chatter_.TotalVariationDegps(r.simulated_s);
  for (int i = 0; i < 3; ++i) {
    r.effort.rate_limited_fraction[i] =
        r.simulated_s > 0.0 ? saturation[i].rate_limited_s / r.simulated_s : 0.0;
  }
  r.diverged = diverged;
  r.diverged_at_s = diverged_at_s;
  return r;
}

}  // namespace hgv::loop
