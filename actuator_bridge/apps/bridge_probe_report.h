#pragma once
// The pieces of hgv_can_bridge_probe's JSON report: counters by reason and surface, round-trip
// percentiles, each servo's last heartbeat, the bus's own counts, fail-safe causes as words.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "hgv/can/bridge_counters.h"
#include "hgv/can/can_bus.h"
#include "hgv/can/servo_bridge.h"

namespace hgv::can {

// "commands_stopped,servo_silent,...": the failsafe_cause bits set in `causes`.
std::string CausesText(uint32_t causes);
nlohmann::json CountersJson(const BridgeCounters& counters);
// count, min, median, p90, p99, max (nearest rank below); {"count": 0} for no samples.
nlohmann::json Percentiles(std::vector<double> samples);
nlohmann::json HeartbeatJson(const SurfaceFeedback& feedback);
nlohmann::json BusStatsJson(const BusStats& stats);

}  // namespace hgv::can
