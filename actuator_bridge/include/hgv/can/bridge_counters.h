#pragma once
// What the bridge's CAN half counts: every rejected frame by reason (reject_reason.h), per
// surface, and the events that lead to the fail-safe.

#include <array>
#include <cstdint>
#include <string>

#include "hgv/can/can_mapping.h"
#include "hgv/can/reject_reason.h"

namespace hgv::can {

struct SurfaceCounters {
  std::array<uint64_t, kRejectReasonCount> rejected{};
  uint64_t feedback_accepted = 0;
  uint64_t heartbeats_accepted = 0;
  uint64_t lost_frames = 0;  // counter gaps tolerated (max_delta_counter > 1)
  uint64_t commands_sent = 0;
  uint64_t command_saturations = 0;  // command clamped to command_range_deg (or not finite)
  uint64_t heartbeat_timeouts = 0;   // servo went silent
  uint64_t feedback_timeouts = 0;    // commands went unanswered for feedback_timeout_s
  uint64_t RejectedTotal() const;
};

struct BridgeCounters {
  std::array<SurfaceCounters, kSurfaceCount> surfaces{};
  uint64_t frames_received = 0;
  uint64_t unknown_id = 0;      // received identifiers that are no feedback/heartbeat
  uint64_t tx_would_block = 0;  // ENOBUFS/EAGAIN: frame kept and retried
  uint64_t tx_superseded = 0;   // a kept frame replaced by a newer command before it went out
  uint64_t tx_errors = 0;
  uint64_t bus_errors = 0;           // error frames
  uint64_t bus_off_events = 0;       // bus-off confirmed by the interface (a fail-safe cause)
  uint64_t bus_off_frames = 0;       // error frames claiming bus-off
  uint64_t bus_off_unconfirmed = 0;  // ... that the interface's own state did not confirm
  uint64_t controller_queries = 0;
  uint64_t failsafe_entries = 0;
  uint64_t Rejected(RejectReason reason) const;  // summed over surfaces
  uint64_t RejectedTotal() const;
};

}  // namespace hgv::can
