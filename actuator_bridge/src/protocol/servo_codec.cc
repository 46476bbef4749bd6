#include "hgv/can/servo_codec.h"

#include <cmath>
#include <limits>

#include "hgv/units.h"

namespace hgv::can {
namespace {

double Clamp(double v, double lo, double hi, bool* clamped) {
  if (v < lo) {
    *clamped = true;
    return lo;
  }
  if (v > hi) {
    *clamped = true;
    return hi;
  }
  return v;
}

// True if value lies within [lo, hi] up to half a bit of quantisation.
bool InRange(double value, double lo, double hi, double per_bit) {
  return value >= lo - 0.5 * per_bit && value <= hi + 0.5 * per_bit;
}

void PutS16(uint8_t* p, int16_t v, ByteOrder order) {
  PutU16(p, static_cast<uint16_t>(v), order);
}
int16_t GetS16(const uint8_t* p, ByteOrder order) {
  return static_cast<int16_t>(GetU16(p, order));
}

EncodeStatus Status(bool saturated) {
  return saturated ? EncodeStatus::kSaturated : EncodeStatus::kOk;
}

}  // namespace

int16_t ScaleToInt16(double value, double per_bit, bool* saturated) {
  const double raw = std::round(value / per_bit);
  constexpr double kMin = std::numeric_limits<int16_t>::min();
  constexpr double kMax = std::numeric_limits<int16_t>::max();
  return static_cast<int16_t>(Clamp(raw, kMin, kMax, saturated));
}

uint8_t ScaleToUint8(double value, double per_bit, bool* saturated) {
  const double raw = std::round(value / per_bit);
  return static_cast<uint8_t>(Clamp(raw, 0.0, 255.0, saturated));
}

void PutU16(uint8_t* p, uint16_t v, ByteOrder order) {
  const auto lo = static_cast<uint8_t>(v & 0xFF);
  const auto hi = static_cast<uint8_t>(v >> 8);
  if (order == ByteOrder::kLittleEndian) {
    p[0] = lo;
    p[1] = hi;
  } else {
    p[0] = hi;
    p[1] = lo;
  }
}

uint16_t GetU16(const uint8_t* p, ByteOrder order) {
  return order == ByteOrder::kLittleEndian ? static_cast<uint16_t>(p[0] | (p[1] << 8))
                                           : static_cast<uint16_t>((p[0] << 8) | p[1]);
}

EncodeStatus ServoCodec::EncodeCommand(const CommandMessage& m, uint8_t* data) const {
  const ScalingConfig& s = c_.scaling;
  bool saturated = false;
  double deg = m.deflection_rad * kRadToDeg;
  const bool finite = std::isfinite(deg);
  if (!finite) deg = c_.neutral_deg;
  deg = Clamp(deg, c_.command_min_deg, c_.command_max_deg, &saturated);
  PutS16(data + 2, ScaleToInt16(deg, s.deflection_deg_per_bit, &saturated), s.byte_order);
  PutU16(data + 4, m.step, s.byte_order);
  data[6] = static_cast<uint8_t>(m.mode);
  data[7] = 0;
  if (!finite) return EncodeStatus::kNotFinite;
  return Status(saturated);
}

EncodeStatus ServoCodec::EncodeFeedback(const FeedbackMessage& m, uint8_t* data) const {
  const ScalingConfig& s = c_.scaling;
  bool saturated = false;
  const double deg = m.position_rad * kRadToDeg;
  const double rate = m.rate_radps * kRadToDeg;
  if (!std::isfinite(deg) || !std::isfinite(rate)) return EncodeStatus::kNotFinite;
  PutS16(data + 2, ScaleToInt16(deg, s.deflection_deg_per_bit, &saturated), s.byte_order);
  PutU16(data + 4, m.step, s.byte_order);
  PutS16(data + 6, ScaleToInt16(rate, s.rate_degps_per_bit, &saturated), s.byte_order);
  return Status(saturated);
}

EncodeStatus ServoCodec::EncodeHeartbeat(const HeartbeatMessage& m, uint8_t* data) const {
  const ScalingConfig& s = c_.scaling;
  bool saturated = false;
  data[2] = static_cast<uint8_t>(m.state);
  data[3] = static_cast<uint8_t>(m.fault);
  data[4] = m.error_flags;
  data[5] = ScaleToUint8(m.gain, s.gain_per_bit, &saturated);
  PutS16(data + 6, ScaleToInt16(m.bias_rad * kRadToDeg, s.bias_deg_per_bit, &saturated),
         s.byte_order);
  return Status(saturated);
}

EncodeStatus ServoCodec::EncodeFaultCommand(const FaultCommandMessage& m, uint8_t* data) const {
  const ScalingConfig& s = c_.scaling;
  bool saturated = false;
  data[2] = static_cast<uint8_t>(m.action);
  data[3] = m.profile_index;
  data[4] = ScaleToUint8(m.gain, s.gain_per_bit, &saturated);
  PutS16(data + 5, ScaleToInt16(m.bias_rad * kRadToDeg, s.bias_deg_per_bit, &saturated),
         s.byte_order);
  data[7] = 0;
  return Status(saturated);
}

DecodeStatus ServoCodec::DecodeCommand(const uint8_t* data, CommandMessage* m) const {
  const ScalingConfig& s = c_.scaling;
  const double deg = GetS16(data + 2, s.byte_order) * s.deflection_deg_per_bit;
  m->deflection_rad = deg / kRadToDeg;
  m->step = GetU16(data + 4, s.byte_order);
  m->mode = static_cast<CommandMode>(data[6]);
  if (data[6] > static_cast<uint8_t>(CommandMode::kRunStart)) return DecodeStatus::kOutOfRange;
  if (!InRange(deg, c_.command_min_deg, c_.command_max_deg, s.deflection_deg_per_bit)) {
    return DecodeStatus::kOutOfRange;
  }
  return DecodeStatus::kOk;
}

DecodeStatus ServoCodec::DecodeFeedback(const uint8_t* data, FeedbackMessage* m) const {
  const ScalingConfig& s = c_.scaling;
  const double deg = GetS16(data + 2, s.byte_order) * s.deflection_deg_per_bit;
  const double rate = GetS16(data + 6, s.byte_order) * s.rate_degps_per_bit;
  m->position_rad = deg / kRadToDeg;
  m->step = GetU16(data + 4, s.byte_order);
  m->rate_radps = rate / kRadToDeg;
  if (!InRange(deg, c_.feedback_min_deg, c_.feedback_max_deg, s.deflection_deg_per_bit) ||
      std::fabs(rate) > c_.feedback_rate_limit_degps + 0.5 * s.rate_degps_per_bit) {
    return DecodeStatus::kOutOfRange;
  }
  return DecodeStatus::kOk;
}

DecodeStatus ServoCodec::DecodeHeartbeat(const uint8_t* data, HeartbeatMessage* m) const {
  const ScalingConfig& s = c_.scaling;
  m->state = static_cast<ServoState>(data[2]);
  m->fault = static_cast<ActiveFault>(data[3]);
  m->error_flags = data[4];
  m->gain = data[5] * s.gain_per_bit;
  m->bias_rad = GetS16(data + 6, s.byte_order) * s.bias_deg_per_bit / kRadToDeg;
  if (data[2] > static_cast<uint8_t>(ServoState::kFailSafeNeutral) ||
      data[3] > static_cast<uint8_t>(ActiveFault::kFloating) || (data[4] & 0xF0) != 0) {
    return DecodeStatus::kOutOfRange;
  }
  return DecodeStatus::kOk;
}

DecodeStatus ServoCodec::DecodeFaultCommand(const uint8_t* data, FaultCommandMessage* m) const {
  const ScalingConfig& s = c_.scaling;
  m->action = static_cast<FaultAction>(data[2]);
  m->profile_index = data[3];
  m->gain = data[4] * s.gain_per_bit;
  m->bias_rad = GetS16(data + 5, s.byte_order) * s.bias_deg_per_bit / kRadToDeg;
  if (data[2] > static_cast<uint8_t>(FaultAction::kFloating)) return DecodeStatus::kOutOfRange;
  return DecodeStatus::kOk;
}

}  // namespace hgv::can
