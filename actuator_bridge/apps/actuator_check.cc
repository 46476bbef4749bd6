#include "actuator_check.h"

#include <cmath>
#include <cstdio>

#include "hgv/units.h"

namespace hgv::can {

const char* CheckOutcomeName(CheckOutcome outcome) {
  switch (outcome) {
    case CheckOutcome::kPass:
      return "pass";
    case CheckOutcome::kFail:
      return "FAIL";
    default:
      return "skipped";
  }
}

ActuatorChecker::ActuatorChecker(CanMappingConfig mapping, CheckOptions options, BusMaker make_bus,
                                 std::function<void()> pump)
    : mapping_(std::move(mapping)),
      options_(options),
      make_bus_(std::move(make_bus)),
      pump_(std::move(pump)) {
  // The checker's own keepalive must not hide the servo's silence, and a slow servo must not
  // put the checker into fail-safe between its steps.
  mapping_.timing.command_timeout_s = 3600.0;
  mapping_.timing.feedback_timeout_s = 3600.0;
}

void ActuatorChecker::Accumulate() {
  last_heartbeat_ns_ = {};
  if (!bridge_) return;
  const BridgeCounters& c = bridge_->Counters();
  for (int i = 0; i < kSurfaceCount; ++i) {
    for (int r = 0; r < kRejectReasonCount; ++r) {
      total_.surfaces[i].rejected[r] += c.surfaces[i].rejected[r];
    }
    total_.surfaces[i].lost_frames += c.surfaces[i].lost_frames;
    total_.surfaces[i].heartbeats_accepted += c.surfaces[i].heartbeats_accepted;
  }
}

// A new bridge process: its E2E counters start at 0 and it knows nothing of the servo.
void ActuatorChecker::NewBridge() {
  Accumulate();
  bridge_.reset();
  bridge_ = std::make_unique<CanServoBridge>(mapping_, make_bus_());
  bridge_->Configure();
  bridge_->Activate();
}

void ActuatorChecker::Observe() {
  for (int i = 0; i < kSurfaceCount; ++i) {
    const SurfaceFeedback& fb = bridge_->Feedback()[i];
    if (fb.heartbeat_seen && fb.heartbeat_rx_ns != last_heartbeat_ns_[i]) {
      last_heartbeat_ns_[i] = fb.heartbeat_rx_ns;
      flags_seen_[i] |= fb.heartbeat.error_flags;
    }
  }
}

void ActuatorChecker::Wait(double seconds) {
  const int64_t end = bridge_->bus().NowNs() + static_cast<int64_t>(seconds * 1e9);
  while (bridge_->bus().NowNs() < end) {
    if (pump_) pump_();
    bridge_->Poll(std::chrono::milliseconds(1));
    Observe();
  }
}

bool ActuatorChecker::Answer(uint32_t step) {
  const int64_t end =
      bridge_->bus().NowNs() + static_cast<int64_t>(options_.answer_timeout_s * 1e9);
  for (;;) {
    bool all = true;
    for (int i = 0; i < kSurfaceCount; ++i) {
      // A new answer (not the one already there) that echoes `step`.
      all = all && bridge_->Counters().surfaces[i].feedback_accepted > answers_before_[i] &&
            bridge_->Feedback()[i].step == step;
    }
    if (all) return true;
    if (bridge_->bus().NowNs() >= end) return false;
    if (pump_) pump_();
    bridge_->Poll(std::chrono::microseconds(200));
    Observe();
  }
}

bool ActuatorChecker::Step(uint32_t step, const Deg3& u_deg, int model_periods) {
  for (int p = 0; p < model_periods; ++p) {
    // Over skipped steps the servo holds the last command; the new one for the last period.
    const Deg3& u = p + 1 < model_periods ? last_u_deg_ : u_deg;
    const int substeps = std::max(1, static_cast<int>(std::lround(mapping_.timing.command_period_s /
                                                                  options_.servo_period_s)));
    for (int s = 0; s < substeps; ++s) {
      for (int i = 0; i < kSurfaceCount; ++i) {
        model_[i] = actuator::ServoStep(model_[i], u[i] * kDegToRad, options_.model,
                                        mapping_.timing.command_period_s / substeps)
                        .state;
      }
    }
  }
  last_u_deg_ = u_deg;
  step_ = step;
  for (int i = 0; i < kSurfaceCount; ++i) {
    answers_before_[i] = bridge_->Counters().surfaces[i].feedback_accepted;
  }
  bridge_->SendCommand(step, {u_deg[0] * kDegToRad, u_deg[1] * kDegToRad, u_deg[2] * kDegToRad});
  return Answer(step);
}

std::string ActuatorChecker::CompareWithModel(uint32_t step) {
  char buf[200];
  for (int i = 0; i < kSurfaceCount; ++i) {
    const double got = bridge_->Feedback()[i].position_rad / kDegToRad;
    const double want = model_[i].position_rad / kDegToRad;
    worst_error_deg_ = std::max(worst_error_deg_, std::fabs(got - want));
    if (std::fabs(got - want) > options_.tolerance_deg) {
      std::snprintf(buf, sizeof buf, "%s at step %u: %.3f deg, the model %.3f deg (tolerance %.3f)",
                    SurfaceName(i), step, got, want, options_.tolerance_deg);
      return buf;
    }
  }
  return "";
}

void ActuatorChecker::ResetModel() {
  for (int i = 0; i < kSurfaceCount; ++i) {
    model_[i] = {bridge_->Feedback()[i].position_rad, 0.0};
    last_u_deg_[i] = mapping_.servos[i].InitialDeg();
  }
}

std::vector<CheckResult> ActuatorChecker::RunAll() {
  NewBridge();
  using Check = CheckResult (ActuatorChecker::*)();
  struct Entry {
    const char* name;
    Check run;
  };
  const Entry checks[] = {{"heartbeat", &ActuatorChecker::Heartbeats},
                          {"run_start", &ActuatorChecker::RunStart},
                          {"step_response", &ActuatorChecker::StepResponse},
                          {"rate_limit", &ActuatorChecker::RateLimit},
                          {"repeated_step", &ActuatorChecker::RepeatedStep},
                          {"skipped_step", &ActuatorChecker::SkippedStep},
                          {"new_run", &ActuatorChecker::NewRun},
                          {"silence_failsafe", &ActuatorChecker::SilenceAndFailSafe},
                          {"fault_command", &ActuatorChecker::FaultAcknowledged}};
  std::vector<CheckResult> out;
  bool blocked = false;  // without heartbeats and a run start nothing else can be judged
  for (const Entry& e : checks) {
    const int64_t t0 = bridge_->bus().NowNs();
    CheckResult r;
    if (blocked) {
      r.detail = "not run: heartbeat and run_start must pass first";
    } else {
      r = (this->*e.run)();
    }
    r.name = e.name;
    r.duration_s = static_cast<double>(bridge_->bus().NowNs() - t0) * 1e-9;
    const std::string n = e.name;
    if (r.outcome == CheckOutcome::kFail && (n == "heartbeat" || n == "run_start")) blocked = true;
    out.push_back(r);
  }
  Accumulate();
  bridge_.reset();
  CheckResult e2e = E2e();
  e2e.name = "e2e";
  out.insert(out.begin() + 1, e2e);
  return out;
}

}  // namespace hgv::can
