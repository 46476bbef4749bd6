#include "counters_json.h"

namespace hgv::can {

nlohmann::json RejectedJson(const std::array<uint64_t, kRejectReasonCount>& rejected) {
  nlohmann::json j = nlohmann::json::object();
  for (int r = 0; r < kRejectReasonCount; ++r) {
    j[RejectReasonName(static_cast<RejectReason>(r))] = rejected[r];
  }
  return j;
}

nlohmann::json BridgeCountersJson(const BridgeCounters& c) {
  std::array<uint64_t, kRejectReasonCount> rejected{};
  for (int r = 0; r < kRejectReasonCount; ++r)
    rejected[r] = c.Rejected(static_cast<RejectReason>(r));
  nlohmann::json j;
  j["rejected"] = RejectedJson(rejected);
  j["rejected_total"] = c.RejectedTotal();
  j["frames_received"] = c.frames_received;
  j["unknown_id"] = c.unknown_id;
  j["tx_would_block"] = c.tx_would_block;
  j["tx_superseded"] = c.tx_superseded;
  j["tx_errors"] = c.tx_errors;
  j["bus_errors"] = c.bus_errors;
  j["bus_off_events"] = c.bus_off_events;
  j["bus_off_frames"] = c.bus_off_frames;
  j["bus_off_unconfirmed"] = c.bus_off_unconfirmed;
  j["failsafe_entries"] = c.failsafe_entries;
  for (int i = 0; i < kSurfaceCount; ++i) {
    const SurfaceCounters& s = c.surfaces[i];
    j["surfaces"][SurfaceName(i)] = {{"rejected", RejectedJson(s.rejected)},
                                     {"feedback_accepted", s.feedback_accepted},
                                     {"heartbeats_accepted", s.heartbeats_accepted},
                                     {"lost_frames", s.lost_frames},
                                     {"commands_sent", s.commands_sent},
                                     {"command_saturations", s.command_saturations},
                                     {"heartbeat_timeouts", s.heartbeat_timeouts},
                                     {"feedback_timeouts", s.feedback_timeouts}};
  }
  return j;
}

nlohmann::json DropCountersJson(const CanBus& bus) {
  nlohmann::json j = nlohmann::json::object();
  for (const DropCounter& d : bus.DropCounters()) j[d.name] = d.count;
  return j;
}

}  // namespace hgv::can
