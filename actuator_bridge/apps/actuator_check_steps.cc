// The checks of ActuatorChecker, in the order they run (actuator_check.h). Each says in its
// detail what it measured, so that a failure names the surface, the step and the numbers.
#include <cmath>
#include <cstdio>
#include <string>

#include "actuator_check.h"
#include "hgv/can/run_start.h"
#include "hgv/units.h"

namespace hgv::can {
namespace {

CheckResult Pass(std::string detail) {
  return {"", CheckOutcome::kPass, std::move(detail), 0.0};
}
CheckResult Fail(std::string detail) {
  return {"", CheckOutcome::kFail, std::move(detail), 0.0};
}
std::string Fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

CheckResult ActuatorChecker::Heartbeats() {
  const double period = mapping_.timing.heartbeat_period_s;
  Wait(2 * period);
  const auto before = bridge_->Counters().surfaces;
  Wait(10 * period);
  std::string counts, missing;
  for (int i = 0; i < kSurfaceCount; ++i) {
    const uint64_t n =
        bridge_->Counters().surfaces[i].heartbeats_accepted - before[i].heartbeats_accepted;
    counts += std::string(counts.empty() ? "" : ", ") + SurfaceName(i) + " " + std::to_string(n);
    if (n < 5 || n > 15) missing += std::string(" ") + SurfaceName(i);
  }
  const std::string what =
      counts + " valid heartbeats in " + Fmt("%.2f s (10 expected)", 10 * period);
  if (!missing.empty()) return Fail("wrong heartbeat count from" + missing + ": " + what);
  return Pass(what);
}

std::string ActuatorChecker::DriveRunStart() {
  RunStarter starter(*bridge_);
  const int64_t end = bridge_->bus().NowNs() + 30'000'000'000LL;
  while (starter.status() == RunStarter::Status::kDriving && bridge_->bus().NowNs() < end) {
    if (pump_) pump_();
    starter.Service(std::chrono::microseconds(200));
  }
  if (starter.status() == RunStarter::Status::kFailed) return starter.failure();
  if (starter.status() != RunStarter::Status::kReady) return "run start: no end within 30 s";
  ResetModel();
  return "";
}

CheckResult ActuatorChecker::RunStart() {
  const std::string failure = DriveRunStart();
  if (!failure.empty()) return Fail(failure);
  return Pass(Fmt("at the initial position, still: %.2f / %.2f / %.2f deg",
                  model_[0].position_rad / kDegToRad, model_[1].position_rad / kDegToRad,
                  model_[2].position_rad / kDegToRad));
}

CheckResult ActuatorChecker::StepResponse() {
  worst_error_deg_ = 0.0;
  for (uint32_t k = 0; k < 200; ++k) {
    if (!Step(k, {5.0, 5.0, 5.0}, 1)) return Fail("no answer to step " + std::to_string(k));
    const std::string e = CompareWithModel(k);
    if (!e.empty()) return Fail("+5 deg step: " + e);
  }
  return Pass(Fmt("200 steps of +5 deg: worst |feedback - model| %.4f deg", worst_error_deg_));
}

CheckResult ActuatorChecker::RateLimit() {
  worst_error_deg_ = 0.0;
  ClearFlags();
  for (uint32_t k = step_ + 1, n = 0; n < 20; ++k, ++n) {
    if (!Step(k, {-25.0, -25.0, -25.0}, 1)) return Fail("no answer to step " + std::to_string(k));
    const std::string e = CompareWithModel(k);
    if (!e.empty()) return Fail("-25 deg step: " + e);
  }
  Wait(2.5 * mapping_.timing.heartbeat_period_s);
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (!(flags_seen_[i] & error_flags::kRateLimited)) {
      return Fail(std::string(SurfaceName(i)) + ": no heartbeat with flag bit 1 (rate limit)");
    }
  }
  return Pass(
      Fmt("20 steps to -25 deg at the rate limit (%.0f deg/s): worst error %.4f deg, "
          "heartbeat bit 1 set",
          options_.model.rate_limit_radps / kDegToRad, worst_error_deg_));
}

CheckResult ActuatorChecker::RepeatedStep() {
  const uint32_t k = step_;
  std::array<double, kSurfaceCount> before{};
  for (int i = 0; i < kSurfaceCount; ++i) before[i] = bridge_->Feedback()[i].position_rad;
  if (!Step(k, {0.0, 0.0, 0.0}, 0))
    return Fail("no answer to the repeated step " + std::to_string(k));
  for (int i = 0; i < kSurfaceCount; ++i) {
    const double moved = (bridge_->Feedback()[i].position_rad - before[i]) / kDegToRad;
    if (std::fabs(moved) > 0.005) {
      return Fail(std::string(SurfaceName(i)) + Fmt(" moved %.3f deg on a repeated step", moved));
    }
  }
  if (!Step(k + 1, {0.0, 0.0, 0.0}, 1)) return Fail("no answer to step " + std::to_string(k + 1));
  const std::string e = CompareWithModel(k + 1);
  if (!e.empty()) return Fail("after the repeated step: " + e);
  return Pass("step " + std::to_string(k) +
              " again: answered, no movement; the next step follows "
              "the new value");
}

CheckResult ActuatorChecker::SkippedStep() {
  const uint32_t k = step_ + 3;
  if (!Step(k, {3.0, 3.0, 3.0}, 3)) return Fail("no answer to step " + std::to_string(k));
  const std::string e = CompareWithModel(k);
  if (!e.empty()) return Fail("two steps skipped: " + e);
  return Pass("steps " + std::to_string(k - 2) + ", " + std::to_string(k - 1) +
              " skipped: the last command held over the gap, step " + std::to_string(k) +
              " answered");
}

CheckResult ActuatorChecker::NewRun() {
  NewBridge();  // counters from 0 and steps from 0 again, with no silence before
  Wait(2 * mapping_.timing.heartbeat_period_s);
  const std::string failure = DriveRunStart();
  if (!failure.empty()) return Fail(failure);
  worst_error_deg_ = 0.0;
  for (uint32_t k = 0; k < 50; ++k) {
    if (!Step(k, {2.0, 2.0, 2.0}, 1))
      return Fail("no answer to step " + std::to_string(k) + " of the new run");
    const std::string e = CompareWithModel(k);
    if (!e.empty()) return Fail("new run: " + e);
  }
  return Pass(
      Fmt("a new bridge (counters and steps from 0): back at the initial position, 50 "
          "steps answered, worst error %.4f deg",
          worst_error_deg_));
}

CheckResult ActuatorChecker::SilenceAndFailSafe() {
  NewBridge();  // sends nothing until its first command
  ClearFlags();
  Wait(options_.servo_timeout_s + 3 * mapping_.timing.heartbeat_period_s);
  for (int i = 0; i < kSurfaceCount; ++i) {
    const HeartbeatMessage& h = bridge_->Feedback()[i].heartbeat;
    if (!(flags_seen_[i] & error_flags::kCommandTimeout) ||
        (h.state != ServoState::kFailSafeHold && h.state != ServoState::kFailSafeNeutral)) {
      return Fail(std::string(SurfaceName(i)) +
                  Fmt(": after %.2f s without commands heartbeat state %.0f, no flag bit 2",
                      options_.servo_timeout_s, static_cast<double>(h.state)));
    }
  }
  // After the silence the restarted counter and step are taken as they are.
  if (!Step(0, last_u_deg_, 0)) {
    return Fail("the first command after the silence (counter and step 0) was not answered");
  }
  ClearFlags();
  Wait(2.5 * mapping_.timing.heartbeat_period_s);
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (bridge_->Feedback()[i].heartbeat.state != ServoState::kOperational) {
      return Fail(std::string(SurfaceName(i)) + ": not operational again after a command");
    }
  }
  return Pass(
      Fmt("silent %.2f s: fail-safe state and bit 2 in the heartbeats; the next command "
          "(counter and step restarted) answered, operational again",
          options_.servo_timeout_s));
}

CheckResult ActuatorChecker::FaultAcknowledged() {
  if (!options_.fault_commands)
    return {"", CheckOutcome::kSkipped, "the servo ignores FaultCommand (allowed)", 0};
  for (int i = 0; i < kSurfaceCount; ++i) {
    bridge_->SendFaultCommand(i, {FaultAction::kGainBias, 0, 0.5, 2.0 * kDegToRad});
  }
  Wait(2.5 * mapping_.timing.heartbeat_period_s);
  for (int i = 0; i < kSurfaceCount; ++i) {
    const HeartbeatMessage& h = bridge_->Feedback()[i].heartbeat;
    if (h.fault != ActiveFault::kGainBias || std::fabs(h.gain - 0.5) > 0.003 ||
        std::fabs(h.bias_rad / kDegToRad - 2.0) > 0.006) {
      return Fail(std::string(SurfaceName(i)) +
                  Fmt(": gain/bias 0.5 / 2 deg sent, heartbeat says fault %.0f gain %.3f bias %.2f",
                      static_cast<double>(h.fault), h.gain, h.bias_rad / kDegToRad));
    }
    bridge_->SendFaultCommand(i, {FaultAction::kClear, 0, 1.0, 0.0});
  }
  Wait(2.5 * mapping_.timing.heartbeat_period_s);
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (bridge_->Feedback()[i].heartbeat.fault != ActiveFault::kNone) {
      return Fail(std::string(SurfaceName(i)) + ": fault not cleared in the heartbeat");
    }
  }
  return Pass("gain 0.5, bias 2 deg acknowledged in the heartbeats, then cleared");
}

CheckResult ActuatorChecker::E2e() const {
  std::string detail;
  uint64_t lost = 0;
  for (int r = 0; r < kRejectReasonCount; ++r) {
    // Echoed steps are judged by the step checks: a late answer to a previous checker's command
    // is no E2E fault.
    if (static_cast<RejectReason>(r) == RejectReason::kStep) continue;
    std::string per;
    uint64_t n = 0;
    for (int i = 0; i < kSurfaceCount; ++i) {
      const uint64_t c = total_.surfaces[i].rejected[r];
      n += c;
      if (c > 0)
        per += std::string(per.empty() ? "" : ", ") + SurfaceName(i) + " " + std::to_string(c);
    }
    if (n > 0) {
      detail += std::string(detail.empty() ? "" : "; ") +
                RejectReasonName(static_cast<RejectReason>(r)) + " " + std::to_string(n) + " (" +
                per + ")";
    }
  }
  for (const SurfaceCounters& s : total_.surfaces) lost += s.lost_frames;
  if (!detail.empty()) return Fail("frames from the servo rejected: " + detail);
  return Pass("every feedback and heartbeat frame passed DLC, data ID, CRC and counter checks (" +
              std::to_string(lost) + " lost)");
}

}  // namespace hgv::can
