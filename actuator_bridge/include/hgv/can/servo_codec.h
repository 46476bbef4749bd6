#pragma once
// Encoding and decoding of the four servo messages (README.md "CAN protocol"). Bytes 0..1 of each
// frame belong to E2E (e2e.h); these functions fill and read bytes 2..7 of an 8-byte frame, with
// the channel's scaling and byte order. Physical values are radians inside, degrees on the wire.

#include <cstdint>

#include "hgv/can/can_mapping.h"

namespace hgv::can {

constexpr uint8_t kServoFrameDlc = 8;

enum class CommandMode : uint8_t {
  kNormal = 0,
  kFailSafeHold = 1,
  kFailSafeNeutral = 2,
  // A new run begins: the bridge drives the servo to the run's initial position with these, and
  // the step numbers restart (README "Servo side: a new run").
  kRunStart = 3,
};
enum class ServoState : uint8_t {
  kInit = 0,             // no command received yet
  kOperational = 1,      // following commands
  kFailSafeHold = 2,     // commands stopped: holding the last command
  kFailSafeNeutral = 3,  // commands stopped: going to neutral
};
enum class ActiveFault : uint8_t { kNone = 0, kGainBias = 1, kStuck = 2, kFloating = 3 };
enum class FaultAction : uint8_t {
  kClear = 0,     // healthy
  kGainBias = 1,  // constant gain and bias from now on
  kProfile = 2,   // the emulator's configured fault profile number profile_index, time base as
                  // configured (eqs. (41)-(43) are profile "paper")
  kStuck = 3,     // stuck where it is, from now on
  kFloating = 4,  // floating, from now on
};

namespace error_flags {
constexpr uint8_t kPositionLimited = 0x01;  // position limit active in the last heartbeat period
constexpr uint8_t kRateLimited = 0x02;      // rate limit active in the last heartbeat period
constexpr uint8_t kCommandTimeout = 0x04;   // no valid command within command_timeout_s
constexpr uint8_t kCommandRejected = 0x08;  // a command frame failed E2E or range checks
}  // namespace error_flags

struct CommandMessage {
  double deflection_rad = 0.0;
  uint16_t step = 0;  // low 16 bits of the bridge's step: the feedback echoes it
  CommandMode mode = CommandMode::kNormal;
};
struct FeedbackMessage {
  double position_rad = 0.0;
  uint16_t step = 0;  // step of the last command the servo applied
  double rate_radps = 0.0;
};
struct HeartbeatMessage {
  ServoState state = ServoState::kInit;
  ActiveFault fault = ActiveFault::kNone;
  uint8_t error_flags = 0;
  double gain = 1.0;      // lambda applied now
  double bias_rad = 0.0;  // rho applied now
};
struct FaultCommandMessage {
  FaultAction action = FaultAction::kClear;
  uint8_t profile_index = 0;
  double gain = 1.0;
  double bias_rad = 0.0;
};

enum class EncodeStatus { kOk, kSaturated, kNotFinite };  // kNotFinite encodes neutral
enum class DecodeStatus { kOk, kOutOfRange };

class ServoCodec {
 public:
  explicit ServoCodec(const ServoChannelConfig& channel) : c_(channel) {}

  EncodeStatus EncodeCommand(const CommandMessage& m, uint8_t* data) const;
  EncodeStatus EncodeFeedback(const FeedbackMessage& m, uint8_t* data) const;
  EncodeStatus EncodeHeartbeat(const HeartbeatMessage& m, uint8_t* data) const;
  EncodeStatus EncodeFaultCommand(const FaultCommandMessage& m, uint8_t* data) const;

  DecodeStatus DecodeCommand(const uint8_t* data, CommandMessage* m) const;
  DecodeStatus DecodeFeedback(const uint8_t* data, FeedbackMessage* m) const;
  DecodeStatus DecodeHeartbeat(const uint8_t* data, HeartbeatMessage* m) const;
  DecodeStatus DecodeFaultCommand(const uint8_t* data, FaultCommandMessage* m) const;

  const ServoChannelConfig& channel() const { return c_; }

 private:
  ServoChannelConfig c_;
};

// Scaled integer fields. Exposed for the tests and the DBC check.
int16_t ScaleToInt16(double value, double per_bit, bool* saturated);
uint8_t ScaleToUint8(double value, double per_bit, bool* saturated);
void PutU16(uint8_t* p, uint16_t v, ByteOrder order);
uint16_t GetU16(const uint8_t* p, ByteOrder order);

}  // namespace hgv::can
