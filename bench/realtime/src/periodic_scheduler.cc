#include "hgv/realtime/periodic_scheduler.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hgv::realtime {

PeriodicScheduler::PeriodicScheduler(Clock& clock, SchedulerConfig config)
    : clock_(clock), config_(config), period_ns_(config.period_ns) {
  if (config.period_ns <= 0) {
    throw std::invalid_argument("PeriodicScheduler: period_ns must be > 0, got " +
                                std::to_string(config.period_ns));
  }
  if (config.grace_ns < 0) {
    throw std::invalid_argument("PeriodicScheduler: grace_ns must be >= 0, got " +
                                std::to_string(config.grace_ns));
  }
}

void PeriodicScheduler::Start() {
  Start(clock_.NowNs());
}

void PeriodicScheduler::Start(int64_t start_ns) {
  start_ns_ = start_ns;
  started_ = true;
  cycle_open_ = false;
  current_ = 0;
  next_ = 0;
  stats_ = SchedulerStats{};
  lateness_.Reset();
}

void PeriodicScheduler::CountMissed(uint64_t first, uint64_t last_exclusive) {
  // Releases k < grace_releases lie in the grace period; counted in O(1), however long the stall.
  const uint64_t grace_releases =
      static_cast<uint64_t>((config_.grace_ns + period_ns_ - 1) / period_ns_);
  const uint64_t split = std::clamp(grace_releases, first, last_exclusive);
  stats_.grace_missed_releases += split - first;
  stats_.missed_releases += last_exclusive - split;
  stats_.releases += last_exclusive - split;
}

void PeriodicScheduler::CloseCycle(int64_t end_ns) {
  if (!cycle_open_) return;
  cycle_open_ = false;
  if (end_ns > ReleaseNs(current_ + 1)) {
    if (InGrace(current_)) {
      ++stats_.grace_overruns;
    } else {
      ++stats_.overruns;
    }
  }
}

Cycle PeriodicScheduler::WaitNextCycle() {
  if (!started_) throw std::logic_error("PeriodicScheduler: WaitNextCycle before Start");
  const int64_t now = clock_.NowNs();
  CloseCycle(now);
  Cycle c;
  if (now < ReleaseNs(next_)) {
    clock_.SleepUntilNs(ReleaseNs(next_));
    c.release_index = next_;
  } else {
    // Serve the latest release that has passed; the ones before it are skipped.
    const uint64_t latest = static_cast<uint64_t>((now - start_ns_) / period_ns_);
    c.release_index = latest;
    c.missed_before = latest - next_;
    CountMissed(next_, latest);
  }
  c.release_ns = ReleaseNs(c.release_index);
  c.wake_ns = clock_.NowNs();
  c.in_grace = InGrace(c.release_index);
  if (c.in_grace) {
    ++stats_.grace_cycles_run;
  } else {
    ++stats_.cycles_run;
    ++stats_.releases;
    lateness_.Record(c.wake_ns - c.release_ns);
  }
  current_ = c.release_index;
  next_ = c.release_index + 1;
  cycle_open_ = true;
  return c;
}

void PeriodicScheduler::EndCycle() {
  CloseCycle(clock_.NowNs());
}

void PeriodicScheduler::Finish() {
  CloseCycle(clock_.NowNs());
}

}  // namespace hgv::realtime
