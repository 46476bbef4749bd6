// The plant in real-time mode: step k runs at release k of an absolute-deadline scheduler
// (bench/realtime/periodic_scheduler.h). Within its cycle it publishes m_k, then waits for the
// feedback of step k at most realtime.feedback_timeout_s and integrates over the step. A loop
// that takes longer than a period therefore makes this cycle end after the next release: an
// overrun, and the releases that passed meanwhile are missed releases, both counted against the
// schedule. The simulation itself never skips a step (the record stays step by step); a missed
// release delays it instead, and is counted. No feedback at all within the timeout: the last
// positions are held and the step is counted as feedback_lost.

#include <cmath>

#include "hgv/realtime/clock.h"
#include "hgv/realtime/periodic_scheduler.h"
#include "plant_node.h"

namespace hgv::participants {

void PlantNode::RunStepsRealtime(std::uint64_t steps) {
  using realtime::LatencyEvent;
  const auto& rc = bench_.realtime;
  realtime::MonotonicClock clock;
  realtime::PeriodicScheduler scheduler(
      clock, {rt_.period_ns(), static_cast<int64_t>(std::llround(rc.grace_s * 1e9))});
  const auto wait = std::chrono::nanoseconds(static_cast<int64_t>(rc.feedback_timeout_s * 1e9));
  std::uint64_t feedback_lost = 0, stale_feedback = 0;
  bool diverged = false;
  std::uint64_t k = 0;
  scheduler.Start();
  for (; k < steps; ++k) {
    if (node_.stop_requested()) {
      FlushRecord(false, false, 0);
      throw dds::NodeError("stopped at step " + std::to_string(k));
    }
    const realtime::Cycle c = scheduler.WaitNextCycle();
    rt_.Mark(k, LatencyEvent::kPlantCycleRelease, c.release_ns);
    const double t = k * dt_s_;
    const plant::AirData air = stepper_.AirData(x_);
    const plant::Measurement m = PublishMeasurement(k, t, air);
    rt_.MarkNow(k, LatencyEvent::kPlantPublishesMeasurements);
    RecordTrueState(k, t, m, air);

    bool have = false;
    int64_t t_rx = 0;
    const auto ready = [&] {
      if (feedback_) {
        while (!have && feedback_->Take(fb_msg_)) {
          have = fb_msg_.stamp().step() == k;
          if (!have) ++stale_feedback;
        }
      } else {
        while (!have && command_->Take(cmd_msg_)) {
          have = cmd_msg_.stamp().step() == k;
          if (!have) ++stale_feedback;
        }
      }
      if (have) t_rx = realtime::MonotonicNowNs();
      return have;
    };
    if (node_.wakeup().WaitFor(wait, ready)) {
      rt_.Mark(k, LatencyEvent::kPlantReceivesFeedback, t_rx);
      deflection_rad_ = feedback_
                            ? dds::ToVector(fb_msg_.position_rad())
                            : actuators_.Step(dds::ToVector(cmd_msg_.command_rad()), t, dt_s_);
    } else {
      ++feedback_lost;  // hold the positions of the last step
    }
    const bool inside = stepper_.AdvanceHeld(t, x_, deflection_rad_);
    if (node_.BeatDue(dds::NodeState::kRunning)) {
      node_.Beat(dds::NodeState::kRunning, k + 1,
                 "deadline misses " + std::to_string(scheduler.stats().deadline_misses()));
    }
    if (!inside) {
      diverged = true;
      ++k;
      break;
    }
  }
  scheduler.Finish();
  FlushRecord(true, diverged, k);
  rt_.WriteStats({{"scheduler", latency::SchedulerJson(scheduler)},
                  {"steps", k},
                  {"feedback_lost", feedback_lost},
                  {"stale_feedback", stale_feedback}});
}

}  // namespace hgv::participants
