#include "hgv/launcher/recorder.h"

#include <cmath>

#include "hgv/actuator/fault_profile.h"
#include "hgv/dds/sample_checks.h"

namespace hgv::launcher {

Recorder::Recorder(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                   int domain_id, const std::array<double, 3>& position_resolution_rad,
                   const dds::SecurityProfile& security)
    : config_(config),
      bench_(bench),
      truth_(config.vehicle, config.uncertainty, config.aero_validity),
      deltas_(truth_, config.vehicle, config.aero_validity),
      dt_s_(config.steps.control_period_s),
      position_resolution_rad_(position_resolution_rad),
      participant_(bench.dds.qos_profiles, bench.dds.participant_profile, domain_id, "launcher",
                   security),
      control_(participant_, dds::kBenchControlTopic, &wakeup_),
      heartbeat_(participant_, dds::kHeartbeatTopic, &wakeup_),
      true_state_(participant_, dds::kTrueStateTopic, &wakeup_),
      estimate_(participant_, dds::kObserverEstimateTopic, &wakeup_) {}

void Recorder::BeginRun(std::uint32_t run_id, bench::ControllerKind kind,
                        std::uint64_t planned_steps) {
  run_id_ = run_id;
  planned_steps_ = planned_steps;
  kind_ = kind;
  status_.clear();
  pending_x_.clear();
  pending_e_.clear();
  joined_ = 0;
  end_seen_ = false;
  end_step_ = 0;
  diverged_ = false;
  diverged_reason_.clear();
  record_.emplace(kind, loop::RecordParams{dt_s_, bench_.record.history_period_s, true}, 0);
  saturation_.emplace(config_.servo, dt_s_, position_resolution_rad_);
}

nlohmann::json Recorder::IntegrityReport() const {
  nlohmann::json j;
  j["participant"] = "launcher";
  j["guid_prefix"] = dds::ToString(participant_.guid_prefix());
  j["dropped"] = participant_.ledger().Report();
  j["dropped_total"] = participant_.ledger().dropped();
  j["name_conflicts"] = participant_.directory().Conflicts();
  j["peers"] = participant_.directory().Peers();
  return j;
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
    // A heartbeat speaks only for its own writer: one in another's name could fail the run or
    // put its text into another participant's mouth.
    const dds::HeartbeatDecision d = dds::AcceptHeartbeat(hb, heartbeat_.last_origin(), run_id_);
    if (d == dds::HeartbeatDecision::kForgedName) {
      heartbeat_.Refuse("heartbeat in another participant's name");
    } else if (d == dds::HeartbeatDecision::kInvalidState) {
      heartbeat_.Refuse("heartbeat with a state outside 0..4");
    }
    if (d != dds::HeartbeatDecision::kAccept) continue;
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
    for (const msg::TrueState& x : xb.samples()) {
      if (dds::AcceptRecordStep(x.stamp().step(), joined_, planned_steps_)) {
        pending_x_.emplace(x.stamp().step(), x);
      }
    }
    if (xb.end_of_run()) {
      end_seen_ = true;
      end_step_ = xb.end_step();
      diverged_ = xb.diverged();
      diverged_reason_ = xb.diverged_reason();
    }
  }
  msg::ObserverEstimateBatch eb;
  while (estimate_.Take(eb)) {
    if (eb.stamp().run_id() != run_id_) continue;
    for (const msg::ObserverEstimate& e : eb.samples()) {
      if (dds::AcceptRecordStep(e.stamp().step(), joined_, planned_steps_)) {
        pending_e_.emplace(e.stamp().step(), e);
      }
    }
  }
  Join();
}

// Consumes steps in order, as the model-in-the-loop runner accumulates them.
void Recorder::Join() {
  while (true) {
    auto xi = pending_x_.find(joined_);
    auto ei = pending_e_.find(joined_);
    if (xi == pending_x_.end() || ei == pending_e_.end()) return;
    const msg::TrueState& xs = xi->second;
    const msg::ObserverEstimate& es = ei->second;
    const std::uint64_t k = joined_;
    loop::StepSignals s;
    s.t_s = k * dt_s_;
    for (int i = 0; i < plant::kStateSize; ++i) s.x[i] = xs.x()[i];
    s.x1d_rad = dds::ToVector(es.x1d_rad());
    s.deflection_rad = dds::ToVector(xs.deflection_rad());
    s.command_rad = dds::ToVector(es.command_rad());
    record_->AddStep(s.x.segment<3>(plant::kMu), s.x1d_rad, s.command_rad, xs.aero_clamped(),
                     es.non_finite_replaced());
    saturation_->Add(k, s.deflection_rad);
    if (record_->SampleDue(k)) {
      s.x1_measured_rad = dds::ToVector(xs.attitude_measured_rad());
      s.delta1_hat = dds::ToVector(es.delta1_hat());
      s.delta3_hat = dds::ToVector(es.delta3_hat());
      s.sliding_S = dds::ToVector(es.sliding_S());
      for (int i = 0; i < 3; ++i) {
        // The fault the servos applied over the previous step (as the MIL runner records it).
        s.fault[i] = actuator::Evaluate(config_.faults[i], k > 0 ? s.t_s - dt_s_ : 0.0);
      }
      record_->AddSample(s, truth_, deltas_);
    }
    pending_x_.erase(xi);
    pending_e_.erase(ei);
    ++joined_;
  }
}

bench::RunResult Recorder::Result() const {
  if (!record_) return bench::RunResult{};
  bench::RunResult r =
      record_->Result(saturation_->record(), diverged_, diverged_ ? end_step_ * dt_s_ : -1.0);
  r.diverged_reason = diverged_reason_;
  return r;
}

}  // namespace hgv::launcher
