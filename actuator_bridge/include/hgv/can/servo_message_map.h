#pragma once
// Which servo message a received identifier is, for the configured mapping.

#include <optional>
#include <vector>

#include "hgv/can/can_bus.h"
#include "hgv/can/can_mapping.h"

namespace hgv::can {

enum class ServoMessageKind { kCommand, kFeedback, kHeartbeat, kFault };

struct ServoMessageRef {
  int surface;
  ServoMessageKind kind;
};

std::optional<ServoMessageRef> LookupServoMessage(const CanMappingConfig& config, uint32_t can_id);
const MessageConfig& MessageOf(const ServoChannelConfig& channel, ServoMessageKind kind);
// Exact-match receive filters for the given kinds of the surfaces in `surfaces` (bit i: surface i).
std::vector<CanFilter> ServoFilters(const CanMappingConfig& config,
                                    const std::vector<ServoMessageKind>& kinds,
                                    unsigned surfaces = 0x7);

}  // namespace hgv::can
