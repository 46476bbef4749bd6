#include "hgv/can/run_start.h"

#include <cmath>
#include <cstdio>

#include "hgv/units.h"

namespace hgv::can {

RunStarter::RunStarter(CanServoBridge& bridge) : bridge_(bridge) {
  for (int i = 0; i < kSurfaceCount; ++i) {
    target_rad_[i] = bridge_.config().servos[i].InitialDeg() * kDegToRad;
  }
  if (!bridge_.config().run_start.enabled) status_ = Status::kReady;
}

bool RunStarter::Answered() const {
  for (const SurfaceFeedback& fb : bridge_.Feedback()) {
    if (!(fb.rx_time_ns > 0 && fb.step == next_ - 1)) return false;
  }
  return true;
}

// One answer to look at: are all surfaces there and still?
void RunStarter::Evaluate() {
  const RunStartConfig& c = bridge_.config().run_start;
  bool all = true;
  for (int i = 0; i < kSurfaceCount; ++i) {
    const SurfaceFeedback& fb = bridge_.Feedback()[i];
    measured_rad_[i] = fb.position_rad;
    all = all && std::fabs(fb.position_rad - target_rad_[i]) <= c.tolerance_deg * kDegToRad &&
          std::fabs(fb.rate_radps) <= c.still_degps * kDegToRad;
  }
  settled_ = all ? settled_ + 1 : 0;
}

void RunStarter::Fail() {
  const RunStartConfig& c = bridge_.config().run_start;
  failure_ = "run start: after " + std::to_string(next_) + " run-start commands";
  char buf[160];
  for (int i = 0; i < kSurfaceCount; ++i) {
    const SurfaceFeedback& fb = bridge_.Feedback()[i];
    const double err_deg = (fb.position_rad - target_rad_[i]) / kDegToRad;
    if (std::fabs(err_deg) <= c.tolerance_deg &&
        std::fabs(fb.rate_radps) <= c.still_degps * kDegToRad)
      continue;
    std::snprintf(buf, sizeof buf, " %s at %.2f deg moving %.2f deg/s (initial %.2f +- %.2f deg)",
                  SurfaceName(i), fb.position_rad / kDegToRad, fb.rate_radps / kDegToRad,
                  target_rad_[i] / kDegToRad, c.tolerance_deg);
    failure_ += buf;
  }
  status_ = Status::kFailed;
}

RunStarter::Status RunStarter::Service(std::chrono::nanoseconds budget) {
  if (status_ != Status::kDriving) return status_;
  const RunStartConfig& c = bridge_.config().run_start;
  const int64_t end = bridge_.bus().NowNs() + budget.count();
  for (;;) {
    bridge_.Poll(std::chrono::nanoseconds(0));
    const int64_t now = bridge_.bus().NowNs();
    if (bridge_.state() == BridgeState::kFailSafe) {
      FailWith("the bridge entered its fail-safe:");
      return status_;
    }
    if (bridge_.state() == BridgeState::kOperational) {
      if (next_ == 0) bridge_.RestartSteps();  // a new step sequence begins here
      if (outstanding_ && !Answered() &&
          now - first_sent_ns_ > static_cast<int64_t>(10 * c.answer_timeout_s * 1e9)) {
        FailWith("no answer to run-start command " + std::to_string(next_ - 1) + " from");
        return status_;
      }
      if (outstanding_ && Answered()) {
        outstanding_ = false;
        Evaluate();
        if (settled_ >= c.settle_commands) {
          bridge_.RestartSteps();
          status_ = Status::kReady;
          return status_;
        }
      }
      if (!outstanding_ && next_ >= static_cast<uint32_t>(c.max_commands)) {
        Fail();
        return status_;
      }
      if (!outstanding_) {
        bridge_.SendCommand(next_++, target_rad_, CommandMode::kRunStart);
        outstanding_ = true;
        sent_ns_ = now;
        first_sent_ns_ = now;
      } else if (now - sent_ns_ > static_cast<int64_t>(c.answer_timeout_s * 1e9)) {
        // Unanswered (a lost frame): the same step again; it moves no servo time.
        bridge_.SendCommand(next_ - 1, target_rad_, CommandMode::kRunStart);
        sent_ns_ = now;
      }
    }
    const int64_t left = end - bridge_.bus().NowNs();
    if (left <= 0) return status_;
    bridge_.Poll(std::chrono::nanoseconds(std::min<int64_t>(left, 1'000'000)));
  }
}

void RunStarter::FailWith(const std::string& what) {
  failure_ = "run start: " + what;
  for (int i = 0; i < kSurfaceCount; ++i) {
    const SurfaceFeedback& fb = bridge_.Feedback()[i];
    if (fb.silent) failure_ += std::string(" ") + SurfaceName(i) + " (silent)";
    if (fb.rx_time_ns == 0) {
      failure_ += std::string(" ") + SurfaceName(i) + " (no answer)";
    } else if (fb.feedback_stopped || fb.step != next_ - 1) {
      failure_ += std::string(" ") + SurfaceName(i) + " (last answer to step " +
                  std::to_string(fb.step) + ")";
    }
  }
  status_ = Status::kFailed;
}

std::string RunStarter::Progress() const {
  if (status_ == Status::kReady) return "";
  if (status_ == Status::kFailed) return failure_ + "; ";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "run start: %u run-start commands, positions %.2f/%.2f/%.2f deg (initial "
                "%.2f/%.2f/%.2f); ",
                next_, measured_rad_[0] / kDegToRad, measured_rad_[1] / kDegToRad,
                measured_rad_[2] / kDegToRad, target_rad_[0] / kDegToRad,
                target_rad_[1] / kDegToRad, target_rad_[2] / kDegToRad);
  return buf;
}

}  // namespace hgv::can
