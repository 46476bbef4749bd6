#include "hgv/realtime/latency_recorder.h"

#include <algorithm>
#include <stdexcept>

namespace hgv::realtime {

LatencyRecorder::LatencyRecorder(size_t window_steps) : slots_(window_steps) {
  if (window_steps == 0) throw std::invalid_argument("LatencyRecorder: window_steps must be > 0");
}

void LatencyRecorder::Mark(uint64_t step, LatencyEvent event, int64_t t_ns) {
  const int e = EventIndex(event);
  if (e < 0 || e >= kLatencyEventCount) return;
  Slot& slot = slots_[step % slots_.size()];
  if (slot.used && slot.step != step) {
    if (step < slot.step) {
      ++stale_marks_;
      return;
    }
    Close(slot);
  }
  if (!slot.used) {
    slot.used = true;
    slot.step = step;
    slot.present = 0;
    ++steps_seen_;
  }
  slot.t_ns[static_cast<size_t>(e)] = t_ns;
  slot.present |= 1u << e;
}

void LatencyRecorder::Close(Slot& slot) {
  for (int e = 1; e < kLatencyEventCount; ++e) {
    const uint32_t both = (1u << e) | (1u << (e - 1));
    if ((slot.present & both) == both) {
      hops_[static_cast<size_t>(e)].Record(slot.t_ns[static_cast<size_t>(e)] -
                                           slot.t_ns[static_cast<size_t>(e - 1)]);
    }
  }
  const uint32_t loop = (1u << EventIndex(kLoopStart)) | (1u << EventIndex(kLoopEnd));
  if ((slot.present & loop) == loop) {
    loop_.Record(slot.t_ns[static_cast<size_t>(EventIndex(kLoopEnd))] -
                 slot.t_ns[static_cast<size_t>(EventIndex(kLoopStart))]);
    ++steps_completed_;
  }
  slot.used = false;
  slot.present = 0;
}

void LatencyRecorder::AddRecords(std::vector<LatencyRecord> records) {
  // Stable: for a repeated (step, event) the later record of the same file still wins.
  std::stable_sort(records.begin(), records.end(),
                   [](const LatencyRecord& a, const LatencyRecord& b) { return a.step < b.step; });
  for (const LatencyRecord& r : records) Mark(r.step, r.event, r.t_ns);
}

void LatencyRecorder::Finish() {
  for (Slot& slot : slots_) {
    if (slot.used) Close(slot);
  }
}

void LatencyRecorder::Merge(const LatencyRecorder& other) {
  for (size_t i = 0; i < hops_.size(); ++i) hops_[i].Merge(other.hops_[i]);
  loop_.Merge(other.loop_);
  steps_completed_ += other.steps_completed_;
  steps_seen_ += other.steps_seen_;
  stale_marks_ += other.stale_marks_;
}

}  // namespace hgv::realtime
