// Codec: every field's scaling, byte order, limits and saturation, with the bytes worked out by
// hand from the README's layout.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hgv/can/servo_codec.h"
#include "hgv/units.h"

namespace hgv::can {
namespace codec_test {

using Frame = std::array<uint8_t, 8>;

ServoChannelConfig Channel(ByteOrder order = ByteOrder::kLittleEndian) {
  ServoChannelConfig c = DefaultCanMapping().servos[0];
  c.scaling.byte_order = order;
  return c;
}

TEST(Codec, CommandBytesLittleEndian) {
  ServoCodec codec(Channel());
  Frame f{};
  CommandMessage m{12.34 * kDegToRad, 0xBEEF, CommandMode::kFailSafeNeutral};
  EXPECT_EQ(codec.EncodeCommand(m, f.data()), EncodeStatus::kOk);
  // 12.34 deg / 0.01 = 1234 = 0x04D2.
  EXPECT_EQ(f[2], 0xD2);
  EXPECT_EQ(f[3], 0x04);
  EXPECT_EQ(f[4], 0xEF);
  EXPECT_EQ(f[5], 0xBE);
  EXPECT_EQ(f[6], 2);
  EXPECT_EQ(f[7], 0);
}

TEST(Codec, CommandBytesBigEndianAndNegative) {
  ServoCodec codec(Channel(ByteOrder::kBigEndian));
  Frame f{};
  codec.EncodeCommand({-0.01 * kDegToRad, 0x0102, CommandMode::kNormal}, f.data());
  EXPECT_EQ(f[2], 0xFF);  // -1 = 0xFFFF
  EXPECT_EQ(f[3], 0xFF);
  EXPECT_EQ(f[4], 0x01);
  EXPECT_EQ(f[5], 0x02);
  codec.EncodeCommand({-29.99 * kDegToRad, 0, CommandMode::kNormal}, f.data());
  EXPECT_EQ(f[2], 0xF4);  // -2999 = 0xF449
  EXPECT_EQ(f[3], 0x49);
}

TEST(Codec, CommandSaturatesAtTheConfiguredRange) {
  ServoCodec codec(Channel());
  Frame f{};
  EXPECT_EQ(codec.EncodeCommand({45.0 * kDegToRad, 0, CommandMode::kNormal}, f.data()),
            EncodeStatus::kSaturated);
  EXPECT_EQ(GetU16(f.data() + 2, ByteOrder::kLittleEndian), 3000);
  EXPECT_EQ(codec.EncodeCommand({-45.0 * kDegToRad, 0, CommandMode::kNormal}, f.data()),
            EncodeStatus::kSaturated);
  EXPECT_EQ(static_cast<int16_t>(GetU16(f.data() + 2, ByteOrder::kLittleEndian)), -3000);
  EXPECT_EQ(codec.EncodeCommand({30.0 * kDegToRad, 0, CommandMode::kNormal}, f.data()),
            EncodeStatus::kOk);
  EXPECT_EQ(GetU16(f.data() + 2, ByteOrder::kLittleEndian), 3000);
}

TEST(Codec, NonFiniteCommandEncodesNeutral) {
  ServoChannelConfig c = Channel();
  c.neutral_deg = 1.5;
  ServoCodec codec(c);
  Frame f{};
  EXPECT_EQ(codec.EncodeCommand({std::nan(""), 0, CommandMode::kNormal}, f.data()),
            EncodeStatus::kNotFinite);
  EXPECT_EQ(GetU16(f.data() + 2, ByteOrder::kLittleEndian), 150);
}

TEST(Codec, CommandDecodeRejectsOutOfRangeAndUnknownMode) {
  ServoCodec codec(Channel());
  Frame f{};
  CommandMessage m;
  PutU16(f.data() + 2, 3001, ByteOrder::kLittleEndian);  // 30.01 deg
  EXPECT_EQ(codec.DecodeCommand(f.data(), &m), DecodeStatus::kOutOfRange);
  PutU16(f.data() + 2, 3000, ByteOrder::kLittleEndian);
  EXPECT_EQ(codec.DecodeCommand(f.data(), &m), DecodeStatus::kOk);
  EXPECT_NEAR(m.deflection_rad, 30.0 * kDegToRad, 1e-12);
  f[6] = 3;  // run start
  EXPECT_EQ(codec.DecodeCommand(f.data(), &m), DecodeStatus::kOk);
  EXPECT_EQ(m.mode, CommandMode::kRunStart);
  f[6] = 4;
  EXPECT_EQ(codec.DecodeCommand(f.data(), &m), DecodeStatus::kOutOfRange);
}

TEST(Codec, FeedbackFieldsAndRange) {
  ServoCodec codec(Channel());
  Frame f{};
  EXPECT_EQ(codec.EncodeFeedback({-7.5 * kDegToRad, 65535, 123.4 * kDegToRad}, f.data()),
            EncodeStatus::kOk);
  EXPECT_EQ(static_cast<int16_t>(GetU16(f.data() + 2, ByteOrder::kLittleEndian)), -750);
  EXPECT_EQ(GetU16(f.data() + 4, ByteOrder::kLittleEndian), 65535);
  EXPECT_EQ(GetU16(f.data() + 6, ByteOrder::kLittleEndian), 1234);
  FeedbackMessage m;
  EXPECT_EQ(codec.DecodeFeedback(f.data(), &m), DecodeStatus::kOk);
  EXPECT_NEAR(m.position_rad, -7.5 * kDegToRad, 1e-12);
  EXPECT_NEAR(m.rate_radps, 123.4 * kDegToRad, 1e-9);
  EXPECT_EQ(m.step, 65535);

  PutU16(f.data() + 2, 3500, ByteOrder::kLittleEndian);  // 35.00: the edge is in range
  EXPECT_EQ(codec.DecodeFeedback(f.data(), &m), DecodeStatus::kOk);
  PutU16(f.data() + 2, 3501, ByteOrder::kLittleEndian);
  EXPECT_EQ(codec.DecodeFeedback(f.data(), &m), DecodeStatus::kOutOfRange);
  PutU16(f.data() + 2, 0, ByteOrder::kLittleEndian);
  PutU16(f.data() + 6, static_cast<uint16_t>(-4001), ByteOrder::kLittleEndian);  // -400.1 deg/s
  EXPECT_EQ(codec.DecodeFeedback(f.data(), &m), DecodeStatus::kOutOfRange);
}

TEST(Codec, FeedbackRateSaturatesItsInt16) {
  ServoCodec codec(Channel());
  Frame f{};
  // 4000 deg/s / 0.1 = 40000 > 32767.
  EXPECT_EQ(codec.EncodeFeedback({0.0, 0, 4000.0 * kDegToRad}, f.data()), EncodeStatus::kSaturated);
  EXPECT_EQ(GetU16(f.data() + 6, ByteOrder::kLittleEndian), 32767);
}

TEST(Codec, HeartbeatFieldsAndRange) {
  ServoCodec codec(Channel());
  Frame f{};
  HeartbeatMessage h{ServoState::kFailSafeHold, ActiveFault::kGainBias,
                     error_flags::kRateLimited | error_flags::kCommandTimeout, 0.4,
                     -10.0 * kDegToRad};
  EXPECT_EQ(codec.EncodeHeartbeat(h, f.data()), EncodeStatus::kOk);
  EXPECT_EQ(f[2], 2);
  EXPECT_EQ(f[3], 1);
  EXPECT_EQ(f[4], 0x06);
  EXPECT_EQ(f[5], 80);  // 0.4 / 0.005
  EXPECT_EQ(static_cast<int16_t>(GetU16(f.data() + 6, ByteOrder::kLittleEndian)), -1000);
  HeartbeatMessage d;
  EXPECT_EQ(codec.DecodeHeartbeat(f.data(), &d), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(d.gain, 0.4);
  EXPECT_NEAR(d.bias_rad, -10.0 * kDegToRad, 1e-12);
  f[2] = 4;
  EXPECT_EQ(codec.DecodeHeartbeat(f.data(), &d), DecodeStatus::kOutOfRange);
  f[2] = 1;
  f[3] = 4;
  EXPECT_EQ(codec.DecodeHeartbeat(f.data(), &d), DecodeStatus::kOutOfRange);
  f[3] = 0;
  f[4] = 0x10;  // undefined flag
  EXPECT_EQ(codec.DecodeHeartbeat(f.data(), &d), DecodeStatus::kOutOfRange);
}

TEST(Codec, HeartbeatGainSaturatesAt255Bits) {
  ServoCodec codec(Channel());
  Frame f{};
  HeartbeatMessage h;
  h.gain = 1.3;
  EXPECT_EQ(codec.EncodeHeartbeat(h, f.data()), EncodeStatus::kSaturated);
  EXPECT_EQ(f[5], 255);
  h.gain = -0.1;
  EXPECT_EQ(codec.EncodeHeartbeat(h, f.data()), EncodeStatus::kSaturated);
  EXPECT_EQ(f[5], 0);
}

TEST(Codec, FaultCommandFields) {
  ServoCodec codec(Channel());
  Frame f{};
  codec.EncodeFaultCommand({FaultAction::kGainBias, 0, 0.5, 2.0 * kDegToRad}, f.data());
  EXPECT_EQ(f[2], 1);
  EXPECT_EQ(f[4], 100);
  EXPECT_EQ(GetU16(f.data() + 5, ByteOrder::kLittleEndian), 200);
  FaultCommandMessage m;
  EXPECT_EQ(codec.DecodeFaultCommand(f.data(), &m), DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(m.gain, 0.5);
  f[2] = 5;
  EXPECT_EQ(codec.DecodeFaultCommand(f.data(), &m), DecodeStatus::kOutOfRange);
}

TEST(Codec, OtherScalingFromConfig) {
  ServoChannelConfig c = Channel(ByteOrder::kBigEndian);
  c.scaling.deflection_deg_per_bit = 0.05;
  ServoCodec codec(c);
  Frame f{};
  codec.EncodeCommand({10.0 * kDegToRad, 0, CommandMode::kNormal}, f.data());
  EXPECT_EQ(GetU16(f.data() + 2, ByteOrder::kBigEndian), 200);
  EXPECT_EQ(f[2], 0x00);
  EXPECT_EQ(f[3], 0xC8);
}

TEST(Codec, RoundTripWithinHalfABit) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-30.0, 30.0), rate(-400.0, 400.0);
  for (ByteOrder order : {ByteOrder::kLittleEndian, ByteOrder::kBigEndian}) {
    ServoCodec codec(Channel(order));
    for (int i = 0; i < 2000; ++i) {
      Frame f{};
      const double p = pos(rng), r = rate(rng);
      const auto step = static_cast<uint16_t>(rng());
      codec.EncodeFeedback({p * kDegToRad, step, r * kDegToRad}, f.data());
      FeedbackMessage m;
      ASSERT_EQ(codec.DecodeFeedback(f.data(), &m), DecodeStatus::kOk);
      EXPECT_LE(std::fabs(m.position_rad / kDegToRad - p), 0.005 + 1e-9);
      EXPECT_LE(std::fabs(m.rate_radps / kDegToRad - r), 0.05 + 1e-9);
      EXPECT_EQ(m.step, step);
      codec.EncodeCommand({p * kDegToRad, step, CommandMode::kNormal}, f.data());
      CommandMessage c;
      ASSERT_EQ(codec.DecodeCommand(f.data(), &c), DecodeStatus::kOk);
      EXPECT_LE(std::fabs(c.deflection_rad / kDegToRad - p), 0.005 + 1e-9);
    }
  }
}

TEST(Codec, ScaleToInt16Limits) {
  bool sat = false;
  EXPECT_EQ(ScaleToInt16(327.67, 0.01, &sat), 32767);
  EXPECT_FALSE(sat);
  EXPECT_EQ(ScaleToInt16(327.68, 0.01, &sat), 32767);
  EXPECT_TRUE(sat);
  sat = false;
  EXPECT_EQ(ScaleToInt16(-327.68, 0.01, &sat), -32768);
  EXPECT_FALSE(sat);
  EXPECT_EQ(ScaleToInt16(-400.0, 0.01, &sat), -32768);
  EXPECT_TRUE(sat);
}

}  // namespace codec_test
}  // namespace hgv::can
