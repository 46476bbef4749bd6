#pragma once
// CAN ping-pong on any CanBus backend, timed with the latency histogram: the bare CAN hop the
// latency benchmark compares the bench's loop with. The ping sends frame `ping_id` carrying a
// sequence number (u32 little-endian in bytes 0..3), the pong answers each with `pong_id` and the
// same payload; the round trip is taken on the ping side's bus clock (CLOCK_MONOTONIC), from
// just before Write to the Read that returns the matching answer.

#include <atomic>
#include <cstdint>

#include "hgv/can/can_bus.h"
#include "hgv/realtime/latency_histogram.h"

namespace hgv::realtime {

struct CanPingOptions {
  uint32_t ping_id = 0x7E0;
  uint32_t pong_id = 0x7E1;
  uint64_t count = 10000;            // timed pings
  uint64_t warmup = 100;             // untimed pings first (caches, ARP, scheduler)
  double rate_hz = 1000.0;           // pings on absolute deadlines; 0: back to back
  int64_t timeout_ns = 100'000'000;  // a ping unanswered this long is lost
};

struct CanPingResult {
  LatencyHistogram rtt;         // user space: before Write -> Read returned the answer
  LatencyHistogram rtt_kernel;  // before Write -> the answer's receive timestamp
  uint64_t sent = 0;
  uint64_t lost = 0;   // no answer within timeout
  uint64_t stray = 0;  // frames that were not the awaited answer (late answers, noise)
  uint64_t write_failures = 0;
};

// Throws std::invalid_argument for a zero count, negative rate or timeout, or equal ids.
CanPingResult RunCanPing(can::CanBus& bus, const CanPingOptions& options);

// Answers pings until `stop` is set (checked at least every 50 ms); returns the pongs sent.
uint64_t RunCanPong(can::CanBus& bus, const CanPingOptions& options, const std::atomic<bool>& stop);

}  // namespace hgv::realtime
