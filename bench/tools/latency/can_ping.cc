#include "can_ping.h"

#include <chrono>
#include <stdexcept>

#include "hgv/realtime/clock.h"
#include "hgv/realtime/periodic_scheduler.h"

namespace hgv::realtime {
namespace {

can::CanFrame PingFrame(uint32_t id, uint32_t seq) {
  can::CanFrame f;
  f.id = id;
  f.extended = id > 0x7FF;
  f.dlc = 8;
  for (int i = 0; i < 4; ++i) f.data[static_cast<size_t>(i)] = static_cast<uint8_t>(seq >> (8 * i));
  return f;
}

uint32_t SeqOf(const can::CanFrame& f) {
  uint32_t s = 0;
  for (int i = 0; i < 4; ++i) s |= static_cast<uint32_t>(f.data[static_cast<size_t>(i)]) << (8 * i);
  return s;
}

}  // namespace

CanPingResult RunCanPing(can::CanBus& bus, const CanPingOptions& o) {
  if (o.count == 0) throw std::invalid_argument("can ping: count must be > 0");
  if (o.rate_hz < 0.0) throw std::invalid_argument("can ping: rate_hz must be >= 0");
  if (o.timeout_ns <= 0) throw std::invalid_argument("can ping: timeout must be > 0");
  if (o.ping_id == o.pong_id) throw std::invalid_argument("can ping: ping_id == pong_id");
  CanPingResult result;
  MonotonicClock clock;
  const bool paced = o.rate_hz > 0.0;
  PeriodicScheduler scheduler(clock,
                              {paced ? static_cast<int64_t>(1e9 / o.rate_hz) : 1'000'000, 0});
  scheduler.Start();
  const uint64_t total = o.warmup + o.count;
  for (uint64_t i = 0; i < total; ++i) {
    if (paced) scheduler.WaitNextCycle();
    const uint32_t seq = static_cast<uint32_t>(i);
    const bool timed = i >= o.warmup;
    const int64_t t0 = bus.NowNs();
    if (bus.Write(PingFrame(o.ping_id, seq)) != can::WriteStatus::kOk) {
      ++result.write_failures;
      continue;
    }
    if (timed) ++result.sent;
    const int64_t deadline = t0 + o.timeout_ns;
    bool answered = false;
    while (!answered) {
      const int64_t left = deadline - bus.NowNs();
      if (left <= 0) break;
      const can::ReadResult r = bus.Read(std::chrono::nanoseconds(left));
      if (r.status != can::ReadStatus::kFrame) continue;
      if (r.frame.id != o.pong_id || SeqOf(r.frame) != seq) {
        ++result.stray;
        continue;
      }
      const int64_t t1 = bus.NowNs();
      answered = true;
      if (timed) {
        result.rtt.Record(t1 - t0);
        if (r.frame.timestamp_ns > 0) result.rtt_kernel.Record(r.frame.timestamp_ns - t0);
      }
    }
    if (!answered && timed) ++result.lost;
  }
  return result;
}

uint64_t RunCanPong(can::CanBus& bus, const CanPingOptions& o, const std::atomic<bool>& stop) {
  uint64_t pongs = 0;
  while (!stop.load(std::memory_order_relaxed)) {
    const can::ReadResult r = bus.Read(std::chrono::milliseconds(50));
    if (r.status != can::ReadStatus::kFrame || r.frame.id != o.ping_id) continue;
    can::CanFrame answer = r.frame;
    answer.id = o.pong_id;
    answer.extended = o.pong_id > 0x7FF;
    answer.timestamp_ns = 0;
    if (bus.Write(answer) == can::WriteStatus::kOk) ++pongs;
  }
  return pongs;
}

}  // namespace hgv::realtime
