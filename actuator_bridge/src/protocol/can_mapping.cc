#include "hgv/can/can_mapping.h"

#include "hgv/actuator/fault_profile.h"

namespace hgv::can {

const char* SurfaceName(int surface) {
  return actuator::SurfaceName(surface);
}

namespace {
MessageConfig Message(uint32_t can_id, uint16_t data_id) {
  MessageConfig m;
  m.can_id = can_id;
  m.data_id = data_id;
  m.data_id_list.fill(static_cast<uint8_t>(data_id & 0xFF));
  return m;
}
}  // namespace

CanMappingConfig DefaultCanMapping() {
  CanMappingConfig config;
  for (int i = 0; i < kSurfaceCount; ++i) {
    ServoChannelConfig& s = config.servos[i];
    const auto n = static_cast<uint32_t>(i);
    // Lower identifiers win arbitration: commands first, then feedback, heartbeats last.
    s.command = Message(0x110 + n, static_cast<uint16_t>(0x310 + n));
    s.fault = Message(0x120 + n, static_cast<uint16_t>(0x320 + n));
    s.feedback = Message(0x210 + n, static_cast<uint16_t>(0x410 + n));
    s.heartbeat = Message(0x710 + n, static_cast<uint16_t>(0x510 + n));
  }
  return config;
}

}  // namespace hgv::can
