#pragma once
// Per-hop and whole-loop latency statistics from step-tagged event marks. Marks of one step may
// arrive in any order; a step's hops are computed when its slot in a ring of `window_steps` is
// needed by a newer step, or at Finish(). Hop <event i> = t(i) - t(i-1), counted only when the
// step has both marks; the loop = t(plant_receives_feedback) - t(plant_publishes_measurements).
// A repeated mark of the same (step, event) replaces the earlier one: mark an event once the
// step's part is complete (e.g. after the last of the three surfaces' frames).
// Mark() is O(1) and allocation-free; not thread-safe (one recorder per thread, or feed it from
// the merged logs after the run, see AddRecords).

#include <array>
#include <cstdint>
#include <vector>

#include "hgv/realtime/latency_events.h"
#include "hgv/realtime/latency_histogram.h"
#include "hgv/realtime/latency_log.h"

namespace hgv::realtime {

class LatencyRecorder {
 public:
  explicit LatencyRecorder(size_t window_steps = 1024);

  void Mark(uint64_t step, LatencyEvent event, int64_t t_ns);
  // Feeds records from any number of logs (sorted by step here, so file order does not matter).
  void AddRecords(std::vector<LatencyRecord> records);
  // Computes the hops of every step still open. Call before reading the histograms.
  void Finish();

  // The hop ending at `event` (empty for kPlantCycleRelease, which starts the chain).
  const LatencyHistogram& hop(LatencyEvent event) const {
    return hops_[static_cast<size_t>(EventIndex(event))];
  }
  const LatencyHistogram& loop() const { return loop_; }
  uint64_t steps_completed() const { return steps_completed_; }  // with a loop sample
  uint64_t steps_seen() const { return steps_seen_; }
  // Marks for a step whose slot was already reused (arrived more than window_steps late).
  uint64_t stale_marks() const { return stale_marks_; }
  void Merge(const LatencyRecorder& other);

 private:
  struct Slot {
    uint64_t step = 0;
    bool used = false;
    uint32_t present = 0;  // bit i: event i marked
    std::array<int64_t, kLatencyEventCount> t_ns{};
  };
  void Close(Slot& slot);

  std::vector<Slot> slots_;
  std::array<LatencyHistogram, kLatencyEventCount> hops_;
  LatencyHistogram loop_;
  uint64_t steps_completed_ = 0;
  uint64_t steps_seen_ = 0;
  uint64_t stale_marks_ = 0;
};

}  // namespace hgv::realtime
