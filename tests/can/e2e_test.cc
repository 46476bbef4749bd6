// E2E protection: frames built by hand (bitwise CRC over the bytes the README lists) must match
// what the protector writes, and every error class must be told apart by the checker.

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "hgv/can/e2e.h"
#include "hgv/units.h"
#include "support/reference_crc.h"

namespace hgv::can {
namespace e2e_test {

using test::BitwiseCrc;

MessageConfig Message(uint16_t data_id) {
  MessageConfig m;
  m.can_id = 0x210;
  m.data_id = data_id;
  m.data_id_list.fill(static_cast<uint8_t>(data_id & 0xFF));
  return m;
}

using Frame = std::array<uint8_t, 8>;
const Frame kPayload = {0, 0, 0xD2, 0x04, 0x05, 0x00, 0x10, 0x00};

TEST(E2eP11, NibbleModeFrameMatchesHandComputation) {
  E2eConfig cfg;  // P11, nibble
  const MessageConfig m = Message(0x410);
  E2eProtector p(cfg, m);
  Frame f = kPayload;
  p.Protect(f.data(), 8);
  // byte 1: data ID bits 8..11 (4) in the high nibble, counter 0 in the low one.
  EXPECT_EQ(f[1], 0x40);
  // CRC over data ID low byte, 0x00 (nibble mode), then bytes 1..7.
  EXPECT_EQ(f[0], BitwiseCrc(0x1D, {0x10, 0x00, 0x40, 0xD2, 0x04, 0x05, 0x00, 0x10, 0x00}));
}

TEST(E2eP11, BothModeCoversBothDataIdBytes) {
  E2eConfig cfg;
  cfg.data_id_mode = DataIdMode::kBoth;
  E2eProtector p(cfg, Message(0x1234));
  Frame f = kPayload;
  p.Advance();
  p.Advance();
  p.Protect(f.data(), 8);
  EXPECT_EQ(f[1], 0x02);
  EXPECT_EQ(f[0], BitwiseCrc(0x1D, {0x34, 0x12, 0x02, 0xD2, 0x04, 0x05, 0x00, 0x10, 0x00}));
}

TEST(E2eP22, FrameMatchesHandComputationWithDataIdList) {
  E2eConfig cfg;
  cfg.profile = E2eProfile::kP22;
  MessageConfig m = Message(0x410);
  for (int i = 0; i < 16; ++i) m.data_id_list[i] = static_cast<uint8_t>(0xA0 + i);
  E2eProtector p(cfg, m);
  for (int i = 0; i < 3; ++i) p.Advance();
  Frame f = kPayload;
  p.Protect(f.data(), 8);
  EXPECT_EQ(f[1], 0x03);  // no data ID nibble in P22
  // CRC-8H2F over bytes 1..7, then the data ID of counter 3.
  EXPECT_EQ(f[0], BitwiseCrc(0x2F, {0x03, 0xD2, 0x04, 0x05, 0x00, 0x10, 0x00, 0xA3}));
}

struct Link {
  E2eConfig cfg;
  MessageConfig msg;
  E2eProtector tx;
  E2eChecker rx;
  explicit Link(E2eConfig c, MessageConfig m = Message(0x410))
      : cfg(c), msg(m), tx(c, m), rx(c, m, 8) {}
  // The next frame the sender would send (and spend its counter).
  Frame Next() {
    Frame f = kPayload;
    tx.Protect(f.data(), 8);
    tx.Advance();
    return f;
  }
  E2eCheckResult Check(const Frame& f, uint8_t dlc = 8) { return rx.Check(f.data(), dlc); }
};

TEST(E2eChecker, AcceptsConsecutiveFramesAcrossTheCounterWrap) {
  for (E2eProfile profile : {E2eProfile::kP11, E2eProfile::kP22}) {
    E2eConfig cfg;
    cfg.profile = profile;
    Link l(cfg);
    EXPECT_EQ(l.Check(l.Next()).status, E2eStatus::kInitial);
    for (int i = 0; i < 40; ++i) EXPECT_EQ(l.Check(l.Next()).status, E2eStatus::kOk) << i;
  }
}

TEST(E2eChecker, P11CounterRunsZeroToFourteen) {
  Link l(E2eConfig{});
  std::vector<int> counters;
  for (int i = 0; i < 16; ++i) counters.push_back(l.Next()[1] & 0x0F);
  EXPECT_EQ(counters[14], 14);
  EXPECT_EQ(counters[15], 0);
}

TEST(E2eChecker, RepeatedCounter) {
  Link l(E2eConfig{});
  const Frame a = l.Next();
  l.Check(a);
  EXPECT_EQ(l.Check(a).status, E2eStatus::kRepeatedCounter);
  EXPECT_EQ(l.Check(l.Next()).status, E2eStatus::kOk);  // the sequence goes on
}

TEST(E2eChecker, LostFramesWithinMaxDeltaAreCountedNotRejected) {
  E2eConfig cfg;
  cfg.max_delta_counter = 2;
  Link l(cfg);
  l.Check(l.Next());
  l.Next();  // lost
  const E2eCheckResult r = l.Check(l.Next());
  EXPECT_EQ(r.status, E2eStatus::kOkSomeLost);
  EXPECT_EQ(r.lost_frames, 1);
}

TEST(E2eChecker, SkippedCounterBeyondMaxDeltaIsRejectedThenResynced) {
  E2eConfig cfg;
  cfg.max_delta_counter = 2;
  Link l(cfg);
  l.Check(l.Next());
  l.Next();
  l.Next();  // two lost
  const E2eCheckResult r = l.Check(l.Next());
  EXPECT_EQ(r.status, E2eStatus::kSkippedCounter);
  EXPECT_EQ(r.lost_frames, 2);
  EXPECT_EQ(l.Check(l.Next()).status, E2eStatus::kOk);
}

TEST(E2eChecker, CorruptedBitIsWrongCrc) {
  Link l(E2eConfig{});
  l.Check(l.Next());
  Frame f = l.Next();
  f[3] ^= 0x08;
  EXPECT_EQ(l.Check(f).status, E2eStatus::kWrongCrc);
}

TEST(E2eChecker, WrongDataIdNibbleIsToldApart) {
  E2eConfig cfg;
  Link sender(cfg, Message(0x510));  // heartbeat data ID on the feedback's identifier
  Link l(cfg, Message(0x410));
  EXPECT_EQ(l.Check(sender.Next()).status, E2eStatus::kWrongDataId);
  // Same nibble, other low byte: only the CRC can tell.
  Link same_nibble(cfg, Message(0x411));
  EXPECT_EQ(l.Check(same_nibble.Next()).status, E2eStatus::kWrongCrc);
}

TEST(E2eChecker, WrongDataIdInBothModeAndP22IsACrcError) {
  for (E2eProfile profile : {E2eProfile::kP11, E2eProfile::kP22}) {
    E2eConfig cfg;
    cfg.profile = profile;
    cfg.data_id_mode = DataIdMode::kBoth;
    Link sender(cfg, Message(0x0512));  // P22 sees only the low byte
    Link l(cfg, Message(0x0411));
    EXPECT_EQ(l.Check(sender.Next()).status, E2eStatus::kWrongCrc);
  }
}

TEST(E2eChecker, WrongDlc) {
  Link l(E2eConfig{});
  EXPECT_EQ(l.Check(l.Next(), 7).status, E2eStatus::kWrongDlc);
  EXPECT_EQ(l.Check(l.Next(), 1).status, E2eStatus::kWrongDlc);
}

TEST(E2eChecker, P11CounterFifteenIsInvalidEvenWithAGoodCrc) {
  E2eConfig cfg;
  const MessageConfig m = Message(0x410);
  Frame f = kPayload;
  f[1] = 0x4F;
  f[0] = E2eCrc(cfg, m, f.data(), 8);
  E2eChecker rx(cfg, m, 8);
  EXPECT_EQ(rx.Check(f.data(), 8).status, E2eStatus::kInvalidCounter);
}

TEST(E2eChecker, ResyncAcceptsAnyCounterOnce) {
  Link l(E2eConfig{});
  l.Check(l.Next());
  for (int i = 0; i < 6; ++i) l.Next();
  l.rx.Resync();
  EXPECT_EQ(l.Check(l.Next()).status, E2eStatus::kInitial);
}

// README "counter sequence": a sender silent for longer than the silence time (a restarted
// bridge, a rebooted servo) starts again at any counter, and its first frame is taken as it is.
TEST(E2eChecker, AfterASilenceARestartedCounterIsTakenAsItIs) {
  Link l(E2eConfig{});
  const int64_t silence_ns = 500'000'000;
  EXPECT_EQ(l.rx.CheckAt(l.Next().data(), 8, 0, silence_ns).status, E2eStatus::kInitial);
  for (int i = 0; i < 6; ++i) l.Next();  // counter 7 is next: a skip of 6 without the silence
  EXPECT_EQ(l.rx.CheckAt(l.Next().data(), 8, 600'000'000, silence_ns).status, E2eStatus::kInitial);
  EXPECT_EQ(l.rx.resyncs(), 1u);
  EXPECT_EQ(l.rx.CheckAt(l.Next().data(), 8, 601'000'000, silence_ns).status, E2eStatus::kOk);
}

TEST(E2eChecker, WithinTheSilenceTimeASkippedCounterIsStillRejected) {
  Link l(E2eConfig{});
  const int64_t silence_ns = 500'000'000;
  l.rx.CheckAt(l.Next().data(), 8, 0, silence_ns);
  for (int i = 0; i < 6; ++i) l.Next();
  EXPECT_EQ(l.rx.CheckAt(l.Next().data(), 8, 400'000'000, silence_ns).status,
            E2eStatus::kSkippedCounter);
  EXPECT_EQ(l.rx.resyncs(), 0u);
}

TEST(E2eChecker, RejectedFramesDoNotEndTheSilence) {
  Link l(E2eConfig{});
  const int64_t silence_ns = 500'000'000;
  l.rx.CheckAt(l.Next().data(), 8, 0, silence_ns);
  Frame bad = l.Next();
  bad[0] ^= 0x01;  // CRC error at 0.4 s: not a sign of life
  EXPECT_EQ(l.rx.CheckAt(bad.data(), 8, 400'000'000, silence_ns).status, E2eStatus::kWrongCrc);
  for (int i = 0; i < 5; ++i) l.Next();
  EXPECT_EQ(l.rx.CheckAt(l.Next().data(), 8, 600'000'000, silence_ns).status, E2eStatus::kInitial);
}

}  // namespace e2e_test
}  // namespace hgv::can

#include "hgv/can/servo_codec.h"

namespace hgv::can {
namespace e2e_test {

// The worked example of actuator_bridge/README.md, byte for byte.
TEST(ReadmeExample, AileronCommandFrame) {
  const CanMappingConfig map = DefaultCanMapping();
  Frame f{};
  ServoCodec(map.servos[0]).EncodeCommand({12.34 * kDegToRad, 5, CommandMode::kNormal}, f.data());
  E2eProtector(map.e2e, map.servos[0].command).Protect(f.data(), 8);
  const Frame expected = {0xBA, 0x30, 0xD2, 0x04, 0x05, 0x00, 0x00, 0x00};
  EXPECT_EQ(f, expected);
  EXPECT_EQ(map.servos[0].command.can_id, 0x110u);
}

}  // namespace e2e_test
}  // namespace hgv::can
