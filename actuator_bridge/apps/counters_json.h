#pragma once
// Rejected-frame counts as JSON, keyed by reject reason ("crc": 2, ...): the same words in the
// bridge probe's and the servo emulator's reports (the vcan tests read both).

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>

#include "hgv/can/bridge_counters.h"
#include "hgv/can/can_bus.h"
#include "hgv/can/reject_reason.h"

namespace hgv::can {

nlohmann::json RejectedJson(const std::array<uint64_t, kRejectReasonCount>& rejected);
// Every counter of the bridge's CAN half: totals by reason, bus errors, per surface.
nlohmann::json BridgeCountersJson(const BridgeCounters& counters);
// What the bus's backend dropped before the protocol saw it (cannelloni), by name.
nlohmann::json DropCountersJson(const CanBus& bus);

}  // namespace hgv::can
