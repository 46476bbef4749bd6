#pragma once
// One direction of an emulated link: Ethernet frames in, each released `delay` after it arrived,
// or lost. The pure part of the bench's link emulator (hgv_link_emulator): no clock, no device,
// times are given by the caller, so tests drive it with an injected clock.
//
// Loss is decided per frame in the order of arrival by a generator seeded from the run's seed
// (std::mt19937_64, whose sequence the standard fixes): two runs with the same seed and the same
// frames lose the same ones. Frames wait in a ring allocated once (capacity slots of
// max_frame_bytes): pushing, releasing and counting never allocate. A full ring drops the new
// frame (counted as overflow), like a WAN emulator's full queue; a frame larger than a slot is
// dropped as oversize. The delay is constant, so frames leave in the order they came.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "hgv/realtime/latency_histogram.h"

namespace hgv::link {

struct DelayLineCounters {
  std::uint64_t frames_in = 0;  // every frame offered, kept or dropped
  std::uint64_t frames_out = 0;
  std::uint64_t dropped_loss = 0;
  std::uint64_t dropped_overflow = 0;
  std::uint64_t dropped_oversize = 0;
  std::size_t max_queue_depth = 0;
};

class DelayLine {
 public:
  struct Frame {
    const std::uint8_t* data;
    std::size_t bytes;
    std::int64_t release_ns;
  };

  // loss_pct in [0, 100]; delay_ns >= 0; capacity and max_frame_bytes > 0. Throws
  // std::invalid_argument otherwise.
  DelayLine(std::int64_t delay_ns, double loss_pct, std::uint64_t seed, std::size_t capacity = 4096,
            std::size_t max_frame_bytes = 2048);

  // The frame that arrived at arrival_ns (not earlier than the previous one's). True if queued.
  bool Push(std::int64_t arrival_ns, const std::uint8_t* data, std::size_t bytes);

  bool empty() const { return count_ == 0; }
  std::size_t depth() const { return count_; }
  // The oldest frame; only when !empty().
  Frame front() const;
  // Removes the oldest frame, sent at sent_ns: its lateness (sent - release) is recorded.
  void Pop(std::int64_t sent_ns);

  std::int64_t delay_ns() const { return delay_ns_; }
  const DelayLineCounters& counters() const { return counters_; }
  // How late frames left after their release time (what the emulator's wake-ups cost).
  const realtime::LatencyHistogram& lateness() const { return lateness_; }

 private:
  bool Lose();

  std::int64_t delay_ns_;
  double loss_fraction_;
  std::mt19937_64 random_;
  std::size_t max_frame_bytes_;
  std::vector<std::uint8_t> storage_;  // capacity * max_frame_bytes
  struct Slot {
    std::size_t bytes = 0;
    std::int64_t release_ns = 0;
  };
  std::vector<Slot> slots_;
  std::size_t head_ = 0;   // oldest
  std::size_t count_ = 0;  // queued
  DelayLineCounters counters_;
  realtime::LatencyHistogram lateness_;
};

}  // namespace hgv::link
