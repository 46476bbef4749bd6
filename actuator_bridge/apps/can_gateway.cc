#include "can_gateway.h"

namespace hgv::can {

namespace {
// How long a forwarding thread waits in one Read before it looks at the stop flag again: frames
// wake it at once, so this bounds only how long Stop() takes.
constexpr std::chrono::milliseconds kStopCheck(50);
}  // namespace

uint64_t CanGateway::Forward(CanBus& from, CanBus& to, Direction& d,
                             std::chrono::nanoseconds timeout) {
  uint64_t forwarded = 0;
  ReadResult r = from.Read(timeout);
  // The backlog without waiting again, bounded so that a flood cannot starve the stop check.
  for (int handled = 0; r.status != ReadStatus::kTimeout && handled < 1024; ++handled) {
    if (r.status == ReadStatus::kFrame) {
      if (to.Write(r.frame) == WriteStatus::kOk) {
        d.frames.fetch_add(1, std::memory_order_relaxed);
        ++forwarded;
      } else {
        d.dropped.fetch_add(1, std::memory_order_relaxed);
      }
    } else if (r.status == ReadStatus::kBusError) {
      d.bus_errors.fetch_add(1, std::memory_order_relaxed);
    } else {
      d.read_errors.fetch_add(1, std::memory_order_relaxed);
      break;  // an I/O error repeats at once: let the caller's timeout pace it
    }
    r = from.Read(std::chrono::nanoseconds(0));
  }
  return forwarded;
}

uint64_t CanGateway::ForwardCanToUdp(std::chrono::nanoseconds timeout) {
  return Forward(can_, udp_, can_to_udp_, timeout);
}

uint64_t CanGateway::ForwardUdpToCan(std::chrono::nanoseconds timeout) {
  return Forward(udp_, can_, udp_to_can_, timeout);
}

void CanGateway::Start() {
  stop_ = false;
  const auto loop = [this](bool can_side) {
    while (!stop_.load(std::memory_order_relaxed)) {
      const uint64_t errors_before = (can_side ? can_to_udp_ : udp_to_can_).read_errors.load();
      if (can_side) {
        ForwardCanToUdp(kStopCheck);
      } else {
        ForwardUdpToCan(kStopCheck);
      }
      // A broken socket returns at once: do not spin on it.
      if ((can_side ? can_to_udp_ : udp_to_can_).read_errors.load() != errors_before) {
        std::this_thread::sleep_for(kStopCheck);
      }
    }
  };
  can_thread_ = std::thread(loop, true);
  udp_thread_ = std::thread(loop, false);
}

void CanGateway::Stop() {
  stop_ = true;
  if (can_thread_.joinable()) can_thread_.join();
  if (udp_thread_.joinable()) udp_thread_.join();
}

GatewayDirectionCounters CanGateway::Snapshot(const Direction& d) {
  return {d.frames.load(), d.dropped.load(), d.bus_errors.load(), d.read_errors.load()};
}

GatewayCounters CanGateway::counters() const {
  return {Snapshot(can_to_udp_), Snapshot(udp_to_can_)};
}

}  // namespace hgv::can
