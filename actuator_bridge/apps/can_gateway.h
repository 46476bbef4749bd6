#pragma once
// The forwarding core of hgv_can_gateway: every frame read on one bus is written to the other,
// both ways, at once (no batching: a lockstep bench waits on every frame). One thread per
// direction, each the only reader of its source and the only writer of its destination, which is
// the sharing CanBus allows (can_bus.h). Error frames are counted, not forwarded (the cannelloni
// side has no error-frame write). A write the destination refuses (queue full) is a drop: the
// bench's protocol re-sends, and a gateway that waited would delay every frame behind it.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "hgv/can/can_bus.h"

namespace hgv::can {

struct GatewayDirectionCounters {
  uint64_t frames = 0;      // forwarded
  uint64_t dropped = 0;     // the destination refused the write (would block or error)
  uint64_t bus_errors = 0;  // error frames read on the source (not forwarded)
  uint64_t read_errors = 0;
};

struct GatewayCounters {
  GatewayDirectionCounters can_to_udp;
  GatewayDirectionCounters udp_to_can;
};

class CanGateway {
 public:
  // Both buses open, outliving the gateway.
  CanGateway(CanBus& can, CanBus& udp) : can_(can), udp_(udp) {}
  ~CanGateway() { Stop(); }
  CanGateway(const CanGateway&) = delete;
  CanGateway& operator=(const CanGateway&) = delete;

  // Forwards what arrives within `timeout` from one side to the other (the whole backlog, each
  // frame at once). Returns the frames forwarded. What the threads run; tests call it directly.
  uint64_t ForwardCanToUdp(std::chrono::nanoseconds timeout);
  uint64_t ForwardUdpToCan(std::chrono::nanoseconds timeout);

  // Runs both directions on their own threads until Stop().
  void Start();
  void Stop();

  // A consistent-enough snapshot (each counter is read atomically).
  GatewayCounters counters() const;

 private:
  struct Direction {
    std::atomic<uint64_t> frames{0}, dropped{0}, bus_errors{0}, read_errors{0};
  };
  static uint64_t Forward(CanBus& from, CanBus& to, Direction& d, std::chrono::nanoseconds timeout);
  static GatewayDirectionCounters Snapshot(const Direction& d);

  CanBus& can_;
  CanBus& udp_;
  Direction can_to_udp_, udp_to_can_;
  std::atomic<bool> stop_{false};
  std::thread can_thread_, udp_thread_;
};

}  // namespace hgv::can
