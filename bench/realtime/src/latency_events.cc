#include "hgv/realtime/latency_events.h"

namespace hgv::realtime {

std::optional<LatencyEvent> EventFromName(std::string_view name) {
  for (const LatencyEventInfo& info : kLatencyEvents) {
    if (info.name == name) return info.event;
  }
  return std::nullopt;
}

std::optional<LatencyEvent> EventFromIndex(int index) {
  if (index < 0 || index >= kLatencyEventCount) return std::nullopt;
  return kLatencyEvents[static_cast<size_t>(index)].event;
}

}  // namespace hgv::realtime
