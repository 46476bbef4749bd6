// The plant in real-time mode: step k runs at release k of an absolute-deadline scheduler
// (bench/realtime/periodic_scheduler.h). Within its cycle it publishes m_k and integrates over
// the step with the feedback of
//  - step k (schedule chain): it waits for it at most realtime.feedback_timeout_s, so the whole
//    chain must fit in the period; or
//  - step k-1 (schedule pipelined, as a real HIL frame): the feedback of step k is collected
//    after the cycle's work, until just before the next release, and waited for at the next
//    release if it is later still; the chain has a full period plus the plant's slack.
// A loop that takes longer than that makes this cycle end after the next release: an overrun, and
// the releases that passed meanwhile are missed releases, both counted against the schedule. The
// simulation itself never skips a step (the record stays step by step); a missed release delays
// it instead, and is counted. No feedback at all within the timeout: the last positions are held
// and the step is counted as feedback_lost.

#include <cmath>
#include <cstdio>

#include "hgv/dds/sample_checks.h"
#include "hgv/realtime/clock.h"
#include "hgv/realtime/periodic_scheduler.h"
#include "plant_node.h"

namespace hgv::participants {

namespace {
// The pipelined collection stops this long before the next release: the release itself is the
// scheduler's clock_nanosleep, not a condition-variable timeout.
constexpr int64_t kCollectMarginNs = 20'000;
}  // namespace

bool PlantNode::TakeAnswer(std::uint64_t step, std::uint64_t& stale) {
  if (feedback_) {
    while (feedback_->Take(fb_msg_)) {
      if (dds::IsAnswerOf(fb_msg_.stamp(), step, node_.options().run_id)) return true;
      ++stale;
    }
    return false;
  }
  while (command_->Take(cmd_msg_)) {
    if (dds::IsAnswerOf(cmd_msg_.stamp(), step, node_.options().run_id)) return true;
    ++stale;
  }
  return false;
}

bool PlantNode::AwaitAnswer(std::uint64_t step, std::chrono::nanoseconds wait,
                            std::uint64_t& stale) {
  int64_t t_rx = 0;
  const bool got = node_.wakeup().WaitFor(wait, [&] {
    if (t_rx != 0) return true;
    if (!TakeAnswer(step, stale)) return false;
    t_rx = realtime::MonotonicNowNs();
    return true;
  });
  if (got) rt_.Mark(step, realtime::LatencyEvent::kPlantReceivesFeedback, t_rx);
  return got;
}

Eigen::Vector3d PlantNode::AnswerPositions(std::uint64_t step) {
  if (feedback_) return dds::ToVector(fb_msg_.position_rad());
  return actuators_.Step(dds::ToVector(cmd_msg_.command_rad()), step * dt_s_, dt_s_);
}

void PlantNode::RunStepsRealtime(std::uint64_t steps) {
  using realtime::LatencyEvent;
  const auto& rc = bench_.realtime;
  realtime::MonotonicClock clock;
  realtime::PeriodicScheduler scheduler(
      clock, {rt_.period_ns(), static_cast<int64_t>(std::llround(rc.grace_s * 1e9))});
  const auto wait = std::chrono::nanoseconds(static_cast<int64_t>(rc.feedback_timeout_s * 1e9));
  std::uint64_t feedback_lost = 0, stale_feedback = 0;
  bool diverged = false;
  bool have_previous = true;  // pipelined: the answer of step k-1 is in answered_rad_
  std::uint64_t k = 0;
  scheduler.Start();
  for (; k < steps; ++k) {
    if (node_.stop_requested()) {
      FlushRecord(false, false, 0);
      throw dds::NodeError("stopped at step " + std::to_string(k));
    }
    const realtime::Cycle c = scheduler.WaitNextCycle();
    rt_.Mark(k, LatencyEvent::kPlantCycleRelease, c.release_ns);
    if (pipelined_ && !have_previous) {
      // Before m_k goes out: the answer of k-1 cannot be overwritten by k's in keep-last 1.
      have_previous = AwaitAnswer(k - 1, wait, stale_feedback);
      if (have_previous) answered_rad_ = AnswerPositions(k - 1);
    }
    const double t = k * dt_s_;
    const plant::AirData air = stepper_.AirData(x_);
    PublishMeasurement(k, t, air);  // records step k, marks the publication
    if (pipelined_) {
      if (have_previous) deflection_rad_ = answered_rad_;  // else: hold the last positions
      if (!have_previous) ++feedback_lost;
    } else if (AwaitAnswer(k, wait, stale_feedback)) {
      deflection_rad_ = AnswerPositions(k);
    } else {
      ++feedback_lost;  // hold the positions of the last step
    }
    const bool inside = stepper_.AdvanceHeld(t, x_, deflection_rad_);
    if (node_.BeatDue(dds::NodeState::kRunning)) {
      char detail[48];  // no allocation in the loop
      std::snprintf(detail, sizeof detail, "deadline misses %llu",
                    static_cast<unsigned long long>(scheduler.stats().deadline_misses()));
      node_.Beat(dds::NodeState::kRunning, k + 1, detail);
    }
    if (!inside) {
      diverged = true;
      ++k;
      break;
    }
    if (pipelined_) {
      scheduler.EndCycle();
      const int64_t left =
          scheduler.ReleaseNs(c.release_index + 1) - kCollectMarginNs - realtime::MonotonicNowNs();
      have_previous = left > 0 && AwaitAnswer(k, std::chrono::nanoseconds(left), stale_feedback);
      if (have_previous) answered_rad_ = AnswerPositions(k);
    }
  }
  scheduler.Finish();
  FlushRecord(true, diverged, k);
  rt_.WriteStats({{"scheduler", latency::SchedulerJson(scheduler)},
                  {"schedule", bench::ToString(rc.schedule)},
                  {"steps", k},
                  {"feedback_lost", feedback_lost},
                  {"stale_feedback", stale_feedback}});
}

}  // namespace hgv::participants
