// config/hgv_actuators.dbc describes the frames the codec writes: every signal, decoded from
// encoded frames with the DBC's own start bit, length, byte order, sign and factor (a small DBC
// reader here, independent of the codec), gives back the physical value.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <string>

#include "hgv/can/e2e.h"
#include "hgv/can/servo_codec.h"
#include "hgv/units.h"

namespace hgv::can {
namespace dbc_test {

struct Signal {
  int start, length;
  bool little_endian, is_signed;
  double factor, offset;
};
struct Message {
  std::string name;
  int dlc;
  std::map<std::string, Signal> signals;
};

std::map<uint32_t, Message> ReadDbc() {
  std::ifstream in(std::string(HGV_SOURCE_DIR) + "/config/hgv_actuators.dbc");
  EXPECT_TRUE(in.good());
  const std::regex bo(R"(^BO_ (\d+) (\w+): (\d+) (\w+))");
  const std::regex sg(R"(^ SG_ (\w+) : (\d+)\|(\d+)@([01])([+-]) \(([-\d.eE]+),([-\d.eE]+)\))");
  std::map<uint32_t, Message> out;
  uint32_t current = 0;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, bo)) {
      current = static_cast<uint32_t>(std::stoul(m[1]));
      out[current] = Message{m[2], std::stoi(m[3]), {}};
    } else if (std::regex_search(line, m, sg)) {
      out[current].signals[m[1]] = Signal{std::stoi(m[2]), std::stoi(m[3]), m[4] == "1",
                                          m[5] == "-",     std::stod(m[6]), std::stod(m[7])};
    }
  }
  return out;
}

// Intel (little-endian) signal extraction as DBC defines it: start bit = LSB, bit i of byte j is
// bit 8j + i.
double Decode(const Signal& s, const std::array<uint8_t, 8>& d) {
  EXPECT_TRUE(s.little_endian);
  uint64_t raw = 0;
  for (int b = 0; b < s.length; ++b) {
    const int bit = s.start + b;
    raw |= static_cast<uint64_t>((d[bit / 8] >> (bit % 8)) & 1) << b;
  }
  int64_t value = static_cast<int64_t>(raw);
  if (s.is_signed && (raw >> (s.length - 1)) & 1) value -= int64_t{1} << s.length;
  return value * s.factor + s.offset;
}

class Dbc : public ::testing::Test {
 protected:
  std::map<uint32_t, Message> dbc_ = ReadDbc();
  CanMappingConfig map_ = DefaultCanMapping();
  double Sig(uint32_t id, const char* name, const std::array<uint8_t, 8>& d) {
    auto& msg = dbc_.at(id);
    EXPECT_EQ(msg.signals.count(name), 1u) << msg.name << "." << name;
    return Decode(msg.signals.at(name), d);
  }
};

TEST_F(Dbc, HasEveryMessageOfTheDefaultMapping) {
  EXPECT_EQ(dbc_.size(), 12u);
  for (int i = 0; i < kSurfaceCount; ++i) {
    for (uint32_t id : {map_.servos[i].command.can_id, map_.servos[i].feedback.can_id,
                        map_.servos[i].heartbeat.can_id, map_.servos[i].fault.can_id}) {
      ASSERT_EQ(dbc_.count(id), 1u) << std::hex << id;
      EXPECT_EQ(dbc_.at(id).dlc, 8);
    }
  }
}

TEST_F(Dbc, SignalsDecodeWhatTheCodecEncoded) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> deg(-30, 30), rate(-400, 400), gain(0.0, 1.27);
  for (int i = 0; i < kSurfaceCount; ++i) {
    const ServoChannelConfig& ch = map_.servos[i];
    ServoCodec codec(ch);
    E2eProtector cmd_tx(map_.e2e, ch.command);
    for (int n = 0; n < 200; ++n) {
      std::array<uint8_t, 8> f{};
      const CommandMessage c{deg(rng) * kDegToRad, static_cast<uint16_t>(rng()),
                             static_cast<CommandMode>(rng() % 3)};
      codec.EncodeCommand(c, f.data());
      cmd_tx.Protect(f.data(), 8);
      cmd_tx.Advance();
      const uint32_t id = ch.command.can_id;
      EXPECT_NEAR(Sig(id, "DeflectionCmd", f), c.deflection_rad / kDegToRad, 0.005 + 1e-9);
      EXPECT_EQ(Sig(id, "Step", f), c.step);
      EXPECT_EQ(Sig(id, "Mode", f), static_cast<int>(c.mode));
      EXPECT_EQ(Sig(id, "CRC", f), f[0]);
      EXPECT_EQ(Sig(id, "AliveCounter", f), n % 15);
      EXPECT_EQ(Sig(id, "DataIdNibble", f), (ch.command.data_id >> 8) & 0xF);

      const FeedbackMessage b{deg(rng) * kDegToRad, static_cast<uint16_t>(rng()),
                              rate(rng) * kDegToRad};
      codec.EncodeFeedback(b, f.data());
      EXPECT_NEAR(Sig(ch.feedback.can_id, "Position", f), b.position_rad / kDegToRad, 0.005 + 1e-9);
      EXPECT_EQ(Sig(ch.feedback.can_id, "Step", f), b.step);
      EXPECT_NEAR(Sig(ch.feedback.can_id, "Rate", f), b.rate_radps / kDegToRad, 0.05 + 1e-9);

      const HeartbeatMessage h{static_cast<ServoState>(rng() % 4),
                               static_cast<ActiveFault>(rng() % 4),
                               static_cast<uint8_t>(rng() % 16), gain(rng), deg(rng) * kDegToRad};
      codec.EncodeHeartbeat(h, f.data());
      const uint32_t hb = ch.heartbeat.can_id;
      EXPECT_EQ(Sig(hb, "State", f), static_cast<int>(h.state));
      EXPECT_EQ(Sig(hb, "ActiveFault", f), static_cast<int>(h.fault));
      EXPECT_EQ(Sig(hb, "PositionLimited", f),
                (h.error_flags & error_flags::kPositionLimited) ? 1 : 0);
      EXPECT_EQ(Sig(hb, "RateLimited", f), (h.error_flags & error_flags::kRateLimited) ? 1 : 0);
      EXPECT_EQ(Sig(hb, "CommandTimeout", f),
                (h.error_flags & error_flags::kCommandTimeout) ? 1 : 0);
      EXPECT_EQ(Sig(hb, "CommandRejected", f),
                (h.error_flags & error_flags::kCommandRejected) ? 1 : 0);
      EXPECT_NEAR(Sig(hb, "Gain", f), h.gain, 0.0025 + 1e-9);
      EXPECT_NEAR(Sig(hb, "Bias", f), h.bias_rad / kDegToRad, 0.005 + 1e-9);

      const FaultCommandMessage fc{static_cast<FaultAction>(rng() % 5), static_cast<uint8_t>(rng()),
                                   gain(rng), deg(rng) * kDegToRad};
      codec.EncodeFaultCommand(fc, f.data());
      const uint32_t fid = ch.fault.can_id;
      EXPECT_EQ(Sig(fid, "Action", f), static_cast<int>(fc.action));
      EXPECT_EQ(Sig(fid, "ProfileIndex", f), fc.profile_index);
      EXPECT_NEAR(Sig(fid, "Gain", f), fc.gain, 0.0025 + 1e-9);
      EXPECT_NEAR(Sig(fid, "Bias", f), fc.bias_rad / kDegToRad, 0.005 + 1e-9);
    }
  }
}

}  // namespace dbc_test
}  // namespace hgv::can
