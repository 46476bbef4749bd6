// The bridge's CAN half on the in-memory bus: feedback matched by step, the fail-safe on each of
// its causes, ENOBUFS handling, and every rejected frame counted by its reason.

#include <gtest/gtest.h>

#include <linux/can/error.h>

#include "can_rig.h"
#include "hgv/can/e2e.h"
#include "hgv/units.h"

namespace hgv::can {
namespace bridge_test {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;
using test::Rig;

int Rejected(const CanServoBridge& b, int surface, RejectReason r) {
  return static_cast<int>(b.Counters().surfaces[surface].rejected[static_cast<int>(r)]);
}

TEST(Bridge, FeedbackComesBackStepByStepAndFollowsTheServoLag) {
  Rig rig;
  rig.BringUp();
  ASSERT_EQ(rig.bridge->state(), BridgeState::kOperational);
  const double T = rig.map.timing.command_period_s;
  for (uint32_t k = 0; k < 100; ++k) {
    rig.Step(k, {2.0, -1.0, 0.5});
    // 40/(s+40) from rest, sampled at t_(k+1): u (1 - exp(-40 (k+1) T)); 0.01 deg quantisation.
    const double shape = 1.0 - std::exp(-40.0 * (k + 1) * T);
    const auto& fb = rig.bridge->Feedback();
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(fb[i].valid);
      EXPECT_EQ(fb[i].step, k);
      EXPECT_GE(fb[i].round_trip_ns, 0);
    }
    EXPECT_NEAR(rig.PositionDeg(0), 2.0 * shape, 0.0051);
    EXPECT_NEAR(rig.PositionDeg(1), -1.0 * shape, 0.0051);
    EXPECT_NEAR(rig.PositionDeg(2), 0.5 * shape, 0.0051);
  }
  const BridgeCounters& c = rig.bridge->Counters();
  EXPECT_EQ(c.RejectedTotal(), 0u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.surfaces[i].feedback_accepted, 100u);
    EXPECT_EQ(c.surfaces[i].commands_sent, 100u);
  }
  EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);
}

TEST(Bridge, StepEchoIsUnwrappedPastSixteenBits) {
  Rig rig;
  rig.BringUp();
  for (uint32_t k = 65534; k < 65540; ++k) {
    rig.Step(k, {1, 1, 1});
    EXPECT_EQ(rig.bridge->Feedback()[0].step, k);
  }
  EXPECT_EQ(rig.bridge->Counters().RejectedTotal(), 0u);
}

TEST(Bridge, SilentServoLeadsToHoldLastFailSafe) {
  Rig rig;
  rig.BringUp();
  for (uint32_t k = 0; k < 5; ++k) rig.Step(k, {3, -4, 5});
  rig.Idle(0.30, /*service_emulator=*/false);  // the servos stop talking
  EXPECT_EQ(rig.bridge->state(), BridgeState::kFailSafe);
  EXPECT_TRUE(rig.bridge->failsafe_causes() & failsafe_cause::kServoSilent);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(rig.bridge->Feedback()[i].silent);
    EXPECT_FALSE(rig.bridge->Feedback()[i].valid);
    EXPECT_EQ(rig.bridge->Counters().surfaces[i].heartbeat_timeouts, 1u);
  }
  EXPECT_EQ(rig.bridge->Counters().failsafe_entries, 1u);
  rig.Sniffed(0);
  rig.bridge->SendCommand(5, test::Rad({10, 10, 10}));
  rig.Sniffed(0);
  // What the servos are told: the last command before the fail-safe, flagged as such.
  const test::Deg3 hold = {3, -4, 5};
  for (int i = 0; i < 3; ++i) {
    const CanFrame& f = rig.last_seen.at(rig.map.servos[i].command.can_id);
    CommandMessage m;
    ServoCodec(rig.map.servos[i]).DecodeCommand(f.data.data(), &m);
    EXPECT_NEAR(m.deflection_rad / kDegToRad, hold[i], 1e-9);
    EXPECT_EQ(m.mode, CommandMode::kFailSafeHold);
    EXPECT_EQ(m.step, 5);
  }
}

TEST(Bridge, NeutralFailSafeSendsTheConfiguredNeutral) {
  Rig rig;
  rig.map.failsafe.mode = FailSafeMode::kNeutral;
  rig.map.servos[2].neutral_deg = 1.5;
  rig.BringUp();
  rig.Step(0, {3, -4, 5});
  rig.Idle(0.30, false);
  ASSERT_EQ(rig.bridge->state(), BridgeState::kFailSafe);
  rig.Sniffed(0);
  rig.bridge->SendCommand(1, test::Rad({10, 10, 10}));
  rig.Sniffed(0);
  const test::Deg3 neutral = {0, 0, 1.5};
  for (int i = 0; i < 3; ++i) {
    CommandMessage m;
    ServoCodec(rig.map.servos[i])
        .DecodeCommand(rig.last_seen.at(rig.map.servos[i].command.can_id).data.data(), &m);
    EXPECT_NEAR(m.deflection_rad / kDegToRad, neutral[i], 1e-9);
    EXPECT_EQ(m.mode, CommandMode::kFailSafeNeutral);
  }
}

TEST(Bridge, RecoversWhenTheServosTalkAgainUnlessLatched) {
  for (bool latch : {false, true}) {
    Rig rig;
    rig.map.failsafe.latch = latch;
    rig.BringUp();
    rig.Step(0, {1, 1, 1});
    rig.Idle(0.30, false);
    ASSERT_EQ(rig.bridge->state(), BridgeState::kFailSafe);
    rig.Idle(0.10, true);  // heartbeats again
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(rig.bridge->Feedback()[i].silent);
    rig.Step(1, {1, 1, 1});
    // After its silence a servo's counters are taken afresh: nothing is rejected.
    EXPECT_EQ(rig.bridge->Counters().RejectedTotal(), 0u);
    if (!latch) {
      EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);
    } else {
      EXPECT_EQ(rig.bridge->state(), BridgeState::kFailSafe);
      EXPECT_EQ(rig.bridge->failsafe_causes(), 0u);
      rig.bridge->ResetFailSafe();
      EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);
    }
  }
}

TEST(Bridge, CommandsStoppingKeepsTheServosFedWithTheFailSafeCommand) {
  Rig rig;
  rig.BringUp();
  for (uint32_t k = 0; k < 3; ++k) rig.Step(k, {2, 2, 2});
  rig.Sniffed(0);
  rig.Idle(0.40);
  EXPECT_EQ(rig.bridge->state(), BridgeState::kFailSafe);
  EXPECT_EQ(rig.bridge->failsafe_causes(), failsafe_cause::kCommandsStopped);
  const auto keepalive = rig.Sniffed(rig.map.servos[0].command.can_id);
  ASSERT_GE(keepalive.size(), 1u);
  CommandMessage m;
  ServoCodec(rig.map.servos[0]).DecodeCommand(keepalive.back().data.data(), &m);
  EXPECT_EQ(m.step, 2);  // the last step again: a lockstep servo's time does not move
  EXPECT_EQ(m.mode, CommandMode::kFailSafeHold);
  EXPECT_NEAR(m.deflection_rad / kDegToRad, 2.0, 1e-9);
  EXPECT_EQ(rig.emu->status(0).state, ServoState::kOperational);  // fed, so not timed out
  rig.Step(3, {2, 2, 2});
  EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);
}

TEST(Bridge, FeedbackThatStopsWhileHeartbeatsGoOnIsAFailSafeCause) {
  Rig rig;
  rig.deliver_to_emulator = false;  // the servos hear no commands but keep their heartbeats
  rig.BringUp();
  rig.bridge->SendCommand(0, test::Rad({1, 1, 1}));
  rig.Idle(0.20);
  EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);  // 0.25 s not yet over
  rig.Idle(0.10);
  EXPECT_TRUE(rig.bridge->failsafe_causes() & failsafe_cause::kFeedbackStopped);
  EXPECT_FALSE(rig.bridge->failsafe_causes() & failsafe_cause::kServoSilent);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(rig.bridge->Counters().surfaces[i].feedback_timeouts, 1u);
    EXPECT_TRUE(rig.bridge->Feedback()[i].feedback_stopped);
  }
}

TEST(Bridge, WaitForStepDoesNotWaitForSilentServos) {
  Rig rig;
  rig.emulated = 0x3;  // no rudder servo
  rig.BringUp();
  rig.Idle(0.30);
  ASSERT_TRUE(rig.bridge->Feedback()[2].silent);
  rig.bridge->SendCommand(0, test::Rad({1, 1, 1}));
  rig.ServiceEmulator();
  const int64_t t = rig.clock.now_ns();
  EXPECT_TRUE(rig.bridge->WaitForStep(0, milliseconds(50)));
  EXPECT_EQ(rig.clock.now_ns(), t);  // answered at once: nothing waited for the rudder
  rig.bridge->SendCommand(1, test::Rad({1, 1, 1}));  // not serviced: the others do not answer
  EXPECT_FALSE(rig.bridge->WaitForStep(1, milliseconds(20)));
  EXPECT_GE(rig.clock.now_ns() - t, 20'000'000);
}

TEST(Bridge, WriteRefusedWithEnobufsIsRetriedWithConsecutiveCounters) {
  Rig rig;
  rig.BringUp();
  rig.Step(0, {1, 1, 1});
  rig.bridge_bus->FailNextWrites(3);
  rig.bridge->SendCommand(1, test::Rad({1, 1, 1}));
  EXPECT_EQ(rig.bridge->Counters().tx_would_block, 3u);
  rig.ServiceEmulator();
  EXPECT_EQ(rig.emu->counters(0).commands_accepted, 1u);  // step 1 not out yet
  rig.bridge->Poll(nanoseconds(0));                       // retried
  rig.ServiceEmulator();
  rig.bridge->Poll(nanoseconds(0));
  EXPECT_EQ(rig.bridge->Feedback()[0].step, 1u);
  // Refused, then replaced by a newer command before the retry.
  rig.bridge_bus->FailNextWrites(3);
  rig.bridge->SendCommand(2, test::Rad({1, 1, 1}));
  rig.bridge->SendCommand(3, test::Rad({1, 1, 1}));
  EXPECT_EQ(rig.bridge->Counters().tx_superseded, 3u);
  rig.ServiceEmulator();
  rig.bridge->Poll(nanoseconds(0));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(rig.bridge->Feedback()[i].step, 3u);
    EXPECT_EQ(rig.emu->counters(i).commands_accepted, 3u);
    uint64_t rejected = 0;
    for (uint64_t n : rig.emu->counters(i).commands_rejected) rejected += n;
    EXPECT_EQ(rejected, 0u);  // no counter gap seen by the servo
  }
}

BusErrorReport BusOffFrame() {
  BusErrorReport off;
  off.error_class = CAN_ERR_BUSOFF;
  off.bus_off = true;
  return off;
}

// README "Bus-off": the interface's own state, confirmed for bus_off_confirm_s, not a frame.
TEST(Bridge, BusOffIsAFailSafeCauseOnceTheInterfaceConfirmsItUntilItRecovers) {
  Rig rig;
  rig.BringUp();
  rig.Step(0, {1, 1, 1});
  rig.hub.SetControllerStatus({ControllerState::kBusOff, 256, 0});
  rig.hub.InjectError(BusOffFrame());
  rig.bridge->Poll(nanoseconds(0));
  EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);  // not yet confirmed
  rig.Idle(0.12);                                             // > bus_off_confirm_s (0.1 s)
  EXPECT_EQ(rig.bridge->state(), BridgeState::kFailSafe);
  EXPECT_EQ(rig.bridge->failsafe_causes(), failsafe_cause::kBusOff);
  EXPECT_EQ(rig.bridge->Counters().bus_off_events, 1u);
  EXPECT_EQ(rig.bridge->controller_status().tx_errors, 256);
  BusErrorReport restarted;
  restarted.error_class = CAN_ERR_RESTARTED;
  restarted.restarted = true;
  rig.hub.InjectError(restarted);  // the frame alone changes nothing either
  rig.Idle(0.05);
  EXPECT_EQ(rig.bridge->failsafe_causes(), failsafe_cause::kBusOff);
  rig.hub.SetControllerStatus({ControllerState::kErrorActive, 0, 0});
  rig.Idle(0.05);
  rig.Step(1, {1, 1, 1});
  EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);
  EXPECT_EQ(rig.bridge->Counters().bus_errors, 2u);
  EXPECT_EQ(rig.bridge->Counters().bus_off_unconfirmed, 0u);
}

// Issue 12: one unprotected error frame claiming bus-off forced the fail-safe.
TEST(Bridge, ASpoofedBusOffFrameIsCountedButNoFailSafe) {
  for (ControllerState st : {ControllerState::kUnknown, ControllerState::kErrorActive}) {
    Rig rig;
    rig.BringUp();
    rig.Step(0, {1, 1, 1});
    rig.hub.SetControllerStatus({st, -1, -1});
    rig.hub.InjectError(BusOffFrame());
    rig.Idle(0.2);
    rig.Step(1, {1, 1, 1});
    EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational) << ControllerStateName(st);
    EXPECT_EQ(rig.bridge->Counters().bus_off_frames, 1u);
    EXPECT_EQ(rig.bridge->Counters().bus_off_unconfirmed, 1u);
    EXPECT_EQ(rig.bridge->Counters().bus_off_events, 0u);
  }
}

TEST(Bridge, ABusOffShorterThanTheConfirmationTimeIsNoFailSafe) {
  Rig rig;
  rig.BringUp();
  rig.Step(0, {1, 1, 1});
  rig.hub.SetControllerStatus({ControllerState::kBusOff, 256, 0});
  rig.hub.InjectError(BusOffFrame());
  rig.Idle(0.05);
  rig.hub.SetControllerStatus({ControllerState::kErrorActive, 0, 0});
  rig.Idle(0.2);
  EXPECT_EQ(rig.bridge->state(), BridgeState::kOperational);
  EXPECT_EQ(rig.bridge->Counters().failsafe_entries, 0u);
}

class Injector {
 public:
  explicit Injector(Rig& rig) : rig_(rig), ch_(rig.map.servos[2]) {}
  // A copy of the rudder servo's last feedback frame.
  CanFrame Last() {
    rig_.Sniffed(0);
    return rig_.last_seen.at(ch_.feedback.can_id);
  }
  // A feedback frame with a valid E2E for `counter`, built as a third party would.
  CanFrame Valid(uint8_t counter, double position_deg, uint16_t step, const MessageConfig& as) {
    CanFrame f;
    f.id = ch_.feedback.can_id;
    f.dlc = 8;
    ServoCodec(ch_).EncodeFeedback({position_deg * kDegToRad, step, 0.0}, f.data.data());
    f.data[1] = static_cast<uint8_t>(((as.data_id >> 8) & 0xF) << 4 | counter);
    f.data[0] = E2eCrc(rig_.map.e2e, as, f.data.data(), 8);
    return f;
  }
  void Send(const CanFrame& f) {
    rig_.sniffer->Write(f);
    rig_.bridge->Poll(nanoseconds(0));
  }
  const ServoChannelConfig& ch() const { return ch_; }

 private:
  Rig& rig_;
  ServoChannelConfig ch_;
};

TEST(Bridge, CountsEveryRejectedFrameByReason) {
  Rig rig;
  rig.BringUp();
  for (uint32_t k = 0; k < 4; ++k) rig.Step(k, {1, 2, 3});
  const double position = rig.PositionDeg(2);
  Injector in(rig);
  const CanFrame last = in.Last();
  const uint8_t c = last.data[1] & 0x0F;
  const auto& fb = in.ch().feedback;

  CanFrame bad_crc = last;
  bad_crc.data[4] ^= 0x01;
  in.Send(bad_crc);
  CanFrame short_frame = last;
  short_frame.dlc = 7;
  in.Send(short_frame);
  in.Send(in.Valid((c + 1) % 15, 1.0, 3, in.ch().heartbeat));  // another message's data ID
  in.Send(in.Valid(15, 1.0, 3, fb));                           // P11 counter 15
  in.Send(last);                                               // replayed: repeated counter
  in.Send(in.Valid((c + 1) % 15, 40.0, 3, fb));                // 40 deg: outside +-35
  in.Send(in.Valid((c + 2) % 15, 1.0, 9, fb));                 // step 9 was never sent
  in.Send(in.Valid((c + 2 + 5) % 15, 1.0, 3, fb));             // counter jumps by 5

  for (RejectReason r :
       {RejectReason::kCrc, RejectReason::kDlc, RejectReason::kDataId,
        RejectReason::kCounterInvalid, RejectReason::kCounterRepeated, RejectReason::kRange,
        RejectReason::kStep, RejectReason::kCounterSkipped}) {
    EXPECT_EQ(Rejected(*rig.bridge, 2, r), 1) << RejectReasonName(r);
    EXPECT_EQ(Rejected(*rig.bridge, 0, r), 0) << RejectReasonName(r);
  }
  EXPECT_EQ(rig.bridge->Counters().RejectedTotal(), 8u);
  EXPECT_DOUBLE_EQ(rig.PositionDeg(2), position);  // none of them was taken
  EXPECT_EQ(rig.bridge->Counters().surfaces[2].feedback_accepted, 4u);
}

TEST(Bridge, FeedbackOlderThanTheOneTakenIsRejectedAsStep) {
  Rig rig;
  rig.BringUp();
  for (uint32_t k = 0; k < 5; ++k) rig.Step(k, {1, 2, 3});
  Injector in(rig);
  const uint8_t c = in.Last().data[1] & 0x0F;
  in.Send(in.Valid((c + 1) % 15, 1.0, 2, in.ch().feedback));  // good E2E, step 2 after step 4
  EXPECT_EQ(Rejected(*rig.bridge, 2, RejectReason::kStep), 1);
  EXPECT_EQ(rig.bridge->Feedback()[2].step, 4u);
}

// A servo that was silent (rebooted) starts its counters anywhere: taken as they are.
TEST(Bridge, AfterASilentServoItsRestartedCountersAreTakenAsTheyAre) {
  Rig rig;
  rig.BringUp();
  for (uint32_t k = 0; k < 7; ++k) rig.Step(k, {1, 2, 3});
  rig.Idle(0.3, /*service_emulator=*/false);  // > heartbeat_timeout_s: silent
  ASSERT_TRUE(rig.bridge->Feedback()[0].silent);
  rig.emu = std::make_unique<ServoEmulator>(rig.map, rig.emu_config, *rig.emu_bus, 0x7);
  rig.emu->Start();  // a new servo process: its counters start at 0
  rig.Idle(0.06);
  rig.Step(7, {1, 2, 3});
  EXPECT_FALSE(rig.bridge->Feedback()[0].silent);
  EXPECT_EQ(rig.bridge->Counters().Rejected(RejectReason::kCounterSkipped), 0u);
  EXPECT_EQ(rig.bridge->Counters().Rejected(RejectReason::kCounterRepeated), 0u);
  EXPECT_EQ(rig.bridge->Feedback()[0].step, 7u);
}

TEST(Bridge, FeedbackBeforeAnyCommandIsRejectedAsStep) {
  Rig rig;
  rig.BringUp();
  Injector in(rig);
  in.Send(in.Valid(0, 1.0, 0, in.ch().feedback));
  EXPECT_EQ(Rejected(*rig.bridge, 2, RejectReason::kStep), 1);
}

TEST(Bridge, SaturatedCommandsAreCountedAndSentAtTheLimit) {
  Rig rig;
  rig.BringUp();
  rig.Step(0, {45, -45, 10});
  EXPECT_EQ(rig.bridge->Counters().surfaces[0].command_saturations, 1u);
  EXPECT_EQ(rig.bridge->Counters().surfaces[1].command_saturations, 1u);
  EXPECT_EQ(rig.bridge->Counters().surfaces[2].command_saturations, 0u);
  EXPECT_NEAR(rig.bridge->sent_deflections_rad()[0] / kDegToRad, 30.0, 1e-9);
  EXPECT_NEAR(rig.bridge->sent_deflections_rad()[1] / kDegToRad, -30.0, 1e-9);
}

TEST(Bridge, NothingIsSentBeforeActivation) {
  MemoryBusHub hub;
  CanServoBridge bridge(DefaultCanMapping(), hub.Attach("bridge"));
  EXPECT_FALSE(bridge.SendCommand(0, {0, 0, 0}));
  bridge.Configure();
  EXPECT_EQ(bridge.state(), BridgeState::kInactive);
  EXPECT_FALSE(bridge.SendCommand(0, {0, 0, 0}));
  bridge.Activate();
  EXPECT_EQ(bridge.state(), BridgeState::kWaitingForServos);
  EXPECT_TRUE(bridge.SendCommand(0, {0, 0, 0}));
}

// The words of the probe's JSON that tests/can/vcan reads, written out here independently.
TEST(BridgeNames, StatesAndRejectReasons) {
  EXPECT_STREQ(BridgeStateName(BridgeState::kUnconfigured), "unconfigured");
  EXPECT_STREQ(BridgeStateName(BridgeState::kInactive), "inactive");
  EXPECT_STREQ(BridgeStateName(BridgeState::kWaitingForServos), "waiting_for_servos");
  EXPECT_STREQ(BridgeStateName(BridgeState::kOperational), "operational");
  EXPECT_STREQ(BridgeStateName(BridgeState::kFailSafe), "failsafe");
  EXPECT_STREQ(BridgeStateName(static_cast<BridgeState>(42)), "unknown");
  const char* reasons[] = {
      "dlc",   "data_id", "crc", "counter_invalid", "counter_repeated", "counter_skipped",
      "range", "step"};
  ASSERT_EQ(std::size(reasons), static_cast<size_t>(kRejectReasonCount));
  for (int r = 0; r < kRejectReasonCount; ++r) {
    EXPECT_STREQ(RejectReasonName(static_cast<RejectReason>(r)), reasons[r]);
  }
  EXPECT_STREQ(RejectReasonName(RejectReason::kCount), "unknown");
}

}  // namespace bridge_test
}  // namespace hgv::can
