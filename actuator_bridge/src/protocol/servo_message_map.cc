#include "hgv/can/servo_message_map.h"

namespace hgv::can {

const MessageConfig& MessageOf(const ServoChannelConfig& channel, ServoMessageKind kind) {
  switch (kind) {
    case ServoMessageKind::kCommand:
      return channel.command;
    case ServoMessageKind::kFeedback:
      return channel.feedback;
    case ServoMessageKind::kHeartbeat:
      return channel.heartbeat;
    case ServoMessageKind::kFault:
    default:
      return channel.fault;
  }
}

std::optional<ServoMessageRef> LookupServoMessage(const CanMappingConfig& config, uint32_t can_id) {
  for (int i = 0; i < kSurfaceCount; ++i) {
    for (ServoMessageKind k : {ServoMessageKind::kCommand, ServoMessageKind::kFeedback,
                               ServoMessageKind::kHeartbeat, ServoMessageKind::kFault}) {
      if (MessageOf(config.servos[i], k).can_id == can_id) return ServoMessageRef{i, k};
    }
  }
  return std::nullopt;
}

std::vector<CanFilter> ServoFilters(const CanMappingConfig& config,
                                    const std::vector<ServoMessageKind>& kinds, unsigned surfaces) {
  std::vector<CanFilter> filters;
  for (int i = 0; i < kSurfaceCount; ++i) {
    if ((surfaces & (1u << i)) == 0) continue;
    for (ServoMessageKind k : kinds) {
      filters.push_back({MessageOf(config.servos[i], k).can_id, 0x7FF, false});
    }
  }
  return filters;
}

}  // namespace hgv::can
