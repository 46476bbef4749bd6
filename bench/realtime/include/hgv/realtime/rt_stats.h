#pragma once
// A participant's real-time figures as it leaves them in the run folder (rt_<name>_<run>.json),
// for the launcher to merge: its scheduler's counts and wake-up lateness (the plant: the loop's
// deadline), or the cycles of an input-triggered participant, plus what its real-time set-up
// got. Also the slow knob that makes a participant deliberately late (tests of the counting).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "hgv/realtime/latency_histogram.h"
#include "hgv/realtime/periodic_scheduler.h"
#include "hgv/realtime/process_setup.h"

namespace hgv::latency {

nlohmann::json SchedulerJson(const realtime::PeriodicScheduler& scheduler);
// Throws std::runtime_error naming the missing key.
realtime::SchedulerStats SchedulerStatsFromJson(const nlohmann::json& j);
// The lateness histogram as its non-empty buckets, and back (same buckets, so the same
// percentiles; min and max move to their buckets' lower bounds).
realtime::LatencyHistogram HistogramFromBuckets(const nlohmann::json& rows);
nlohmann::json RealtimeReportJson(const realtime::RealtimeReport& report);

// Busy-waits `slow_ns` on every `every`-th step (step % every == every - 1): a participant made
// deliberately late by config. every == 0 or slow_ns == 0: off. Returns whether it slowed.
class SlowKnob {
 public:
  SlowKnob(uint64_t every, int64_t slow_ns);
  bool Apply(uint64_t step) const;
  bool enabled() const { return every_ > 0 && slow_ns_ > 0; }

 private:
  uint64_t every_;
  int64_t slow_ns_;
};

}  // namespace hgv::latency
