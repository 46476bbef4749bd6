#include "hgv/launcher/recorder.h"

#include <cmath>

#include "hgv/actuator/fault_profile.h"

namespace hgv::launcher {

Recorder::Recorder(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                   int domain_id)
    : config_(config),
      bench_(bench),
      truth_(config.vehicle, config.uncertainty, config.aero_validity),
      nominal_(config.vehicle, plant::ModelUncertainty{}, config.aero_validity),
      g2_source_(config.gains, config.vehicle, config.aero_validity),
      dt_s_(config.steps.control_period_s),
      record_every_(std::max(1L, std::lround(bench.record.history_period_s / dt_s_))),
      participant_(bench.dds.qos_profiles, bench.dds.participant_profile, domain_id, "launcher"),
      control_(participant_, dds::kBenchControlTopic, &wakeup_),
      heartbeat_(participant_, dds::kHeartbeatTopic, &wakeup_),
      true_state_(participant_, dds::kTrueStateTopic, &wakeup_),
      estimate_(participant_, dds::kObserverEstimateTopic, &wakeup_) {}

void Recorder::BeginRun(std::uint32_t run_id, bench::ControllerKind kind) {
  run_id_ = run_id;
  kind_ = kind;
  status_.clear();
  pending_x_.clear();
  pending_e_.clear();
  joined_ = 0;
  end_seen_ = false;
  end_step_ = 0;
  diverged_ = false;
  sigma_ = bench::SigmaAccumulator();
  result_ = bench::RunResult();
  result_.controller = kind;
  previous_deflection_.setZero();
}

void Recorder::SendStart(std::uint64_t steps) {
  msg::BenchControl c;
  dds::FillStamp(c.stamp(), 0, 0.0, run_id_, control_seq_);
  c.command(dds::kCommandStart);
  c.controller(bench::ToString(kind_));
  c.steps(steps);
  control_.Write(c);
}

void Recorder::SendStop() {
  msg::BenchControl c;
  dds::FillStamp(c.stamp(), joined_, joined_ * dt_s_, run_id_, control_seq_);
  c.command(dds::kCommandStop);
  c.controller(bench::ToString(kind_));
  control_.Write(c);
}

std::string Recorder::DdsErrors() const {
  std::string s;
  for (const std::string& e :
       {control_.error(), heartbeat_.error(), true_state_.error(), estimate_.error()}) {
    if (!e.empty()) s += (s.empty() ? "" : "; ") + e;
  }
  return s;
}

std::uint64_t Recorder::deadline_misses() const {
  return true_state_.deadlines_missed() + estimate_.deadlines_missed();
}

void Recorder::Poll() {
  msg::Heartbeat hb;
  while (heartbeat_.Take(hb)) {
    if (hb.stamp().run_id() != run_id_) continue;
    ParticipantStatus& s = status_[hb.participant().to_string()];
    s.state = static_cast<dds::NodeState>(hb.state());
    s.step = hb.stamp().step();
    s.detail = hb.detail().to_string();
    s.last_heard = std::chrono::steady_clock::now();
    s.heard = true;
  }
  msg::TrueStateBatch xb;
  while (true_state_.Take(xb)) {
    if (xb.stamp().run_id() != run_id_) continue;
    for (const msg::TrueState& x : xb.samples()) pending_x_.emplace(x.stamp().step(), x);
    if (xb.end_of_run()) {
      end_seen_ = true;
      end_step_ = xb.end_step();
      diverged_ = xb.diverged();
    }
  }
  msg::ObserverEstimateBatch eb;
  while (estimate_.Take(eb)) {
    if (eb.stamp().run_id() != run_id_) continue;
    for (const msg::ObserverEstimate& e : eb.samples()) pending_e_.emplace(e.stamp().step(), e);
  }
  Join();
}

// Consumes steps in order, as the model-in-the-loop runner accumulates them.
void Recorder::Join() {
  const auto& servo = config_.servo;
  while (true) {
    auto xi = pending_x_.find(joined_);
    auto ei = pending_e_.find(joined_);
    if (xi == pending_x_.end() || ei == pending_e_.end()) return;
    const msg::TrueState& xs = xi->second;
    const msg::ObserverEstimate& es = ei->second;
    const std::uint64_t k = joined_;
    const double t = k * dt_s_;
    plant::StateVector xv;
    for (int i = 0; i < plant::kStateSize; ++i) xv[i] = xs.x()[i];
    const Eigen::Vector3d x1_true = xv.segment<3>(plant::kMu);
    const Eigen::Vector3d x1d = dds::ToVector(es.x1d_rad());
    sigma_.Add(x1_true - x1d);
    const Eigen::Vector3d deflection = dds::ToVector(xs.deflection_rad());
    const Eigen::Vector3d command = dds::ToVector(es.command_rad());
    if (xs.aero_clamped()) ++result_.aero_clamped_steps;
    result_.non_finite_replaced = es.non_finite_replaced();

    if (k > 0) {  // deflection of step k acted over step k-1: that is the servo's output then
      const double half_bit = 0.5 * 0.01 * 3.14159265358979323846 / 180.0;
      for (int i = 0; i < 3; ++i) {
        const bool pos = std::abs(deflection[i]) >= servo.position_limit_rad - half_bit;
        const bool rate = std::abs(deflection[i] - previous_deflection_[i]) / dt_s_ >=
                          servo.rate_limit_radps - 2.0 * half_bit / dt_s_;
        auto& sat = result_.saturation[i];
        if (pos) sat.position_limited_s += dt_s_;
        if (rate) sat.rate_limited_s += dt_s_;
        if ((pos || rate) && sat.first_saturation_s < 0) sat.first_saturation_s = t - dt_s_;
      }
    }
    previous_deflection_ = deflection;

    if (static_cast<long>(k) % record_every_ == 0) {
      bench::HistorySample s;
      s.t_s = t;
      s.x1_true = x1_true;
      s.x1_ref = x1d;
      s.x1_measured = dds::ToVector(xs.attitude_measured_rad());
      s.body_rates_radps = xv.segment<3>(plant::kP);
      s.command_rad = command;
      s.deflection_rad = deflection;
      s.delta1_hat = dds::ToVector(es.delta1_hat());
      s.delta1_true = dds::ToVector(xs.delta1_true());
      s.delta3_hat = dds::ToVector(es.delta3_hat());
      // As the model-in-the-loop runner plots it: what the nominal model does not explain.
      const Eigen::Vector3d x2_dot_true = truth_.Derivatives(xv, deflection).segment<3>(plant::kP);
      const Eigen::Vector3d x2_dot_nominal =
          nominal_.Derivatives(xv, Eigen::Vector3d::Zero()).segment<3>(plant::kP);
      const plant::AirData air = truth_.ComputeAirData(xv);
      const Eigen::Matrix3d g2 = g2_source_.G2(air, xv[plant::kAlpha]);
      const Eigen::Matrix3d g1 = control::FtcController::G1(xv[plant::kAlpha], xv[plant::kBeta]);
      s.delta3_true = g1 * (x2_dot_true - x2_dot_nominal - g2 * command);
      s.sliding_S = dds::ToVector(es.sliding_S());
      for (int i = 0; i < 3; ++i) {
        // The fault the servos applied over the previous step (as the MIL runner records it).
        const actuator::AppliedFault a =
            actuator::Evaluate(config_.faults[i], k > 0 ? t - dt_s_ : 0.0);
        s.fault_gain[i] = a.gain;
        s.fault_bias_rad[i] = a.bias_rad;
      }
      s.altitude_m = xv[plant::kH];
      s.V_mps = xv[plant::kV];
      s.mach = air.mach;
      s.dynamic_pressure_Pa = air.dynamic_pressure_Pa;
      result_.history.push_back(s);
    }
    pending_x_.erase(xi);
    pending_e_.erase(ei);
    ++joined_;
    result_.control_steps = joined_;
  }
}

bench::RunResult Recorder::Result() const {
  bench::RunResult r = result_;
  r.sigma_deg = sigma_.SigmaDeg();
  r.simulated_s = r.control_steps * dt_s_;
  r.diverged = diverged_;
  r.diverged_at_s = diverged_ ? end_step_ * dt_s_ : -1.0;
  return r;
}

}  // namespace hgv::launcher
