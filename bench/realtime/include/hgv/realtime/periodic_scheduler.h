#pragma once
// Periodic loop on absolute deadlines. Release k is at start + k*period, for every k, whatever
// happened before: a late cycle never moves the later releases (no re-anchoring), so every
// overrun and every skipped release is counted against the schedule.
//
//   PeriodicScheduler s(clock, {.period_ns = 1'000'000, .grace_ns = 200'000'000});
//   s.Start();
//   while (running) { const Cycle c = s.WaitNextCycle(); Step(c.release_index); }
//   s.Finish();
//
// Counting, for the cycle of release k that finished at time t_end:
//  - overrun: t_end > release k+1 (the work ran past the next release);
//  - missed releases: releases that passed while no cycle could start; the next cycle serves
//    the latest release that has passed, and the ones before it are skipped and counted
//    (Cycle::missed_before tells the caller how many steps it skipped);
//  - lateness: wake-up time minus release time of each cycle that ran.
// Releases earlier than start + grace_ns are start-up: their misses go to the grace counters,
// not to the run's. Everything is in ns on the injected clock.

#include <cstdint>

#include "hgv/realtime/clock.h"
#include "hgv/realtime/latency_histogram.h"

namespace hgv::realtime {

struct SchedulerConfig {
  int64_t period_ns = 1'000'000;
  int64_t grace_ns = 0;  // start-up time whose misses are reported apart
};

struct Cycle {
  uint64_t release_index = 0;  // k: this cycle's release is start + k*period
  int64_t release_ns = 0;
  int64_t wake_ns = 0;         // when WaitNextCycle returned
  uint64_t missed_before = 0;  // releases skipped since the previous cycle
  bool in_grace = false;
};

struct SchedulerStats {
  // After the grace period.
  uint64_t releases = 0;  // releases that have passed: cycles run + missed
  uint64_t cycles_run = 0;
  uint64_t overruns = 0;
  uint64_t missed_releases = 0;
  // A cycle that overran and a release that was skipped are each a missed deadline.
  uint64_t deadline_misses() const { return overruns + missed_releases; }
  // Misses per release (0 before any release).
  double deadline_miss_rate() const {
    return releases ? static_cast<double>(deadline_misses()) / static_cast<double>(releases) : 0.0;
  }
  // During the grace period.
  uint64_t grace_cycles_run = 0;
  uint64_t grace_overruns = 0;
  uint64_t grace_missed_releases = 0;
};

class PeriodicScheduler {
 public:
  // Throws std::invalid_argument if period_ns <= 0 or grace_ns < 0.
  PeriodicScheduler(Clock& clock, SchedulerConfig config);

  // Release 0 is at start_ns (default: now). Resets all counters.
  void Start();
  void Start(int64_t start_ns);
  // Ends the running cycle (its end time is now), sleeps until the next release unless it has
  // passed already, and returns the cycle to run.
  Cycle WaitNextCycle();
  // Ends the running cycle now (its work is done): the caller may then wait for something else
  // until the next release without that wait counting as the cycle's (no-op if none is open).
  void EndCycle();
  // Ends the last cycle so that its overrun is counted; call once when the loop stops.
  void Finish();

  const SchedulerStats& stats() const { return stats_; }
  // Wake-up lateness of the cycles run after the grace period.
  const LatencyHistogram& lateness() const { return lateness_; }
  int64_t ReleaseNs(uint64_t k) const { return start_ns_ + static_cast<int64_t>(k) * period_ns_; }
  const SchedulerConfig& config() const { return config_; }

 private:
  bool InGrace(uint64_t k) const { return ReleaseNs(k) < start_ns_ + config_.grace_ns; }
  void CloseCycle(int64_t end_ns);
  void CountMissed(uint64_t first, uint64_t last_exclusive);

  Clock& clock_;
  SchedulerConfig config_;
  int64_t period_ns_;
  int64_t start_ns_ = 0;
  bool started_ = false;
  bool cycle_open_ = false;
  uint64_t current_ = 0;  // release index of the open (or last) cycle
  uint64_t next_ = 0;     // first release not yet served or counted
  SchedulerStats stats_;
  LatencyHistogram lateness_;
};

}  // namespace hgv::realtime
