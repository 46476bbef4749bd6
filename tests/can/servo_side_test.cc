// The servo side of actuator_bridge/README.md ("Servo side"), one test per statement, against the
// built-in emulator fed raw frames: repeated, skipped, stale and far-ahead steps, the step
// window, re-synchronisation after a silence and at a new run (run-start commands), counters
// restarted by a new bridge.

#include <gtest/gtest.h>

#include <cmath>

#include "servo_side_rig.h"

namespace hgv::can {
namespace servo_side_test {

using test::ServoSideRig;

// The shared model's first-order lag without limits, from p0 towards u over t: independent of
// the emulator's substeps to 1e-4 deg for the 1 ms substeps used here.
double Lag(double p0, double u, double t) {
  return u + (p0 - u) * std::exp(-40.0 * t);
}

TEST(ServoSide, FeedbackOfStepKIsThePositionAtTkPlusOne) {
  ServoSideRig rig;
  rig.Build();
  const auto fb = rig.Command(0, 2.0);
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->step, 0);
  EXPECT_NEAR(fb->position_rad / kDegToRad, Lag(0, 2.0, 0.001), 0.006);
  EXPECT_NEAR(rig.emu->status(0).time_s, 0.001, 1e-12);
}

TEST(ServoSide, RepeatedStepIsAnsweredAgainAndServoTimeDoesNotMove) {
  ServoSideRig rig;
  rig.Build();
  for (uint16_t k = 0; k < 10; ++k) rig.Command(k, 5.0);
  const double t = rig.emu->status(0).time_s;
  const double p = rig.emu->status(0).position_rad;
  const auto fb = rig.Command(9, -5.0);  // the same step again (the bridge's keepalive)
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->step, 9);
  EXPECT_DOUBLE_EQ(rig.emu->status(0).time_s, t);
  EXPECT_DOUBLE_EQ(rig.emu->status(0).position_rad, p);
  // ... but the new command value is what the next step moves towards.
  rig.Command(10, -5.0);
  EXPECT_LT(rig.emu->status(0).position_rad, p);
}

TEST(ServoSide, SkippedStepsHoldTheLastCommandOverTheGap) {
  ServoSideRig rig;
  rig.Build();
  rig.Command(0, 4.0);
  const auto fb = rig.Command(5, 4.0);  // steps 1..4 lost
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->step, 5);
  EXPECT_NEAR(rig.emu->status(0).time_s, 0.006, 1e-12);
  EXPECT_NEAR(fb->position_rad / kDegToRad, Lag(0, 4.0, 0.006), 0.006);
}

TEST(ServoSide, StaleStepIsIgnoredWithoutAnswer) {
  ServoSideRig rig;
  rig.Build();
  for (uint16_t k = 0; k < 5; ++k) rig.Command(k, 1.0);
  EXPECT_FALSE(rig.Command(2, 1.0));
  EXPECT_EQ(rig.counters().stale_commands, 1u);
  EXPECT_EQ(rig.emu->status(0).last_step, 4);
}

// Issue 12: one valid command 31 000 steps ahead made the servo jump 31 s and left every normal
// command after it stale.
TEST(ServoSide, StepFarAheadIsRejectedAndDoesNotWedgeTheServo) {
  ServoSideRig rig;
  rig.Build();
  for (uint16_t k = 0; k < 20; ++k) rig.Command(k, 3.0);
  EXPECT_FALSE(rig.Command(31020, 3.0));
  EXPECT_EQ(rig.Rejected(RejectReason::kStep), 1u);
  EXPECT_NEAR(rig.emu->status(0).time_s, 0.020, 1e-12);
  const auto fb = rig.Command(20, 3.0);
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->step, 20);
}

TEST(ServoSide, StepsUpToTheWindowAheadAreAcceptedOneMoreIsNot) {
  ServoSideRig rig;
  rig.emu_config.step_window = 100;
  rig.Build();
  rig.Command(0, 0.0);
  EXPECT_TRUE(rig.Command(100, 0.0));
  EXPECT_FALSE(rig.Command(201, 0.0));
  EXPECT_EQ(rig.Rejected(RejectReason::kStep), 1u);
  EXPECT_NEAR(rig.emu->status(0).time_s, 0.101, 1e-12);
}

// A sender that really jumped (not a single bad frame) is followed again after the silence: its
// out-of-window commands are not applied, so after command_timeout_s the next one is taken as it
// is.
TEST(ServoSide, ASenderThatReallyJumpedIsFollowedAfterTheCommandTimeout) {
  ServoSideRig rig;
  rig.Build();
  for (uint16_t k = 0; k < 10; ++k) rig.Command(k, 2.0);
  uint16_t k = 5000;
  for (; k < 5050; ++k) {
    rig.clock.Advance(std::chrono::milliseconds(9));  // 0.45 s < command_timeout_s (0.5 s)
    EXPECT_FALSE(rig.Command(k, 2.0)) << k;
  }
  rig.clock.Advance(std::chrono::milliseconds(60));
  const auto fb = rig.Command(k, 2.0);
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->step, k);
  EXPECT_EQ(rig.counters().step_resyncs, 2u);  // the first command, then this one
  EXPECT_NEAR(rig.emu->status(0).time_s, (k + 1) * 0.001, 1e-9);
}

// Issue 12: after a silence the first command with a restarted counter was rejected as
// counter_skipped although the README says it is taken as it is.
TEST(ServoSide, AfterASilenceARestartedCounterAndStepAreTakenAsTheyAre) {
  ServoSideRig rig;
  rig.Build();
  for (uint16_t k = 0; k < 7; ++k) rig.Command(k, 2.0);  // counter now at 7
  rig.Silence(0.6);                                      // > command_timeout_s
  rig.NewSender();                                       // counter 0 again
  const auto fb = rig.Command(0, -2.0);
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->step, 0);
  EXPECT_EQ(rig.Rejected(RejectReason::kCounterSkipped), 0u);
  EXPECT_EQ(rig.counters().counter_resyncs, 1u);
  EXPECT_NEAR(rig.emu->status(0).time_s, 0.001, 1e-12);
  EXPECT_TRUE(rig.Command(1, -2.0));
}

TEST(ServoSide, WithoutASilenceARestartedCounterIsRejected) {
  ServoSideRig rig;
  rig.Build();
  for (uint16_t k = 0; k < 7; ++k) rig.Command(k, 2.0);
  rig.NewSender();
  EXPECT_FALSE(rig.Command(7, 2.0));
  EXPECT_EQ(rig.Rejected(RejectReason::kCounterSkipped), 1u);
}

// A new run: run-start commands (mode 3) are taken whatever their counter and step, move the
// servo towards their value one command period each, and the first normal command after them
// starts the step sequence again (step 0 of the new run).
TEST(ServoSide, RunStartCommandsRestartCountersAndSteps) {
  ServoSideRig rig;
  rig.Build();
  for (uint16_t k = 0; k < 900; ++k) rig.Command(k, 6.0);
  rig.NewSender();  // a new bridge, right away: no silence
  std::optional<FeedbackMessage> fb;
  for (uint16_t p = 0; p < 400; ++p) {
    fb = rig.Command(p, 0.0, CommandMode::kRunStart);
    ASSERT_TRUE(fb) << p;
    EXPECT_EQ(fb->step, p);
  }
  EXPECT_NEAR(fb->position_rad / kDegToRad, Lag(6.0, 0.0, 0.4), 0.006);
  EXPECT_EQ(rig.counters().run_starts, 1u);
  fb = rig.Command(0, 1.0);
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->step, 0);
  EXPECT_NEAR(rig.emu->status(0).time_s, 0.001, 1e-12);
  EXPECT_EQ(rig.counters().stale_commands, 0u);
  EXPECT_EQ(rig.counters().step_resyncs, 3u);  // first command, run start, step 0
}

TEST(ServoSide, ServoTimeoutHoldsTheLastCommandOrGoesNeutralAsConfigured) {
  for (FailSafeMode mode : {FailSafeMode::kHoldLast, FailSafeMode::kNeutral}) {
    ServoSideRig rig;
    rig.emu_config.command_timeout_mode = mode;
    rig.Build();
    for (uint16_t k = 0; k < 300; ++k) rig.Command(k, 8.0);
    rig.Silence(0.55);
    EXPECT_EQ(rig.emu->status(0).state, mode == FailSafeMode::kHoldLast
                                            ? ServoState::kFailSafeHold
                                            : ServoState::kFailSafeNeutral);
    EXPECT_EQ(rig.counters().command_timeouts, 1u);
  }
}

TEST(ServoSide, BeforeAnyCommandTheHeartbeatSaysInitEvery50Ms) {
  ServoSideRig rig;
  rig.Build();
  const auto beats = rig.Silence(0.5);
  ASSERT_GE(beats.size(), 10u);
  EXPECT_LE(beats.size(), 11u);
  for (const HeartbeatMessage& h : beats) EXPECT_EQ(h.state, ServoState::kInit);
}

// A lockstep servo has no time of its own: only a new step moves it. Neither its own
// command timeout (hold or neutral) nor the bridge's keepalive (the same step again) does.
TEST(ServoSide, LockstepServoDoesNotMoveWithoutNewSteps) {
  ServoSideRig rig;
  rig.emu_config.command_timeout_mode = FailSafeMode::kNeutral;
  rig.Build();
  for (uint16_t k = 0; k < 200; ++k) rig.Command(k, 8.0);
  const double p = rig.emu->status(0).position_rad;
  for (int i = 0; i < 10; ++i) rig.Command(199, 0.0, CommandMode::kFailSafeNeutral);
  rig.Silence(1.0);
  EXPECT_EQ(rig.emu->status(0).state, ServoState::kFailSafeNeutral);
  EXPECT_DOUBLE_EQ(rig.emu->status(0).position_rad, p);
}

TEST(ServoSide, HeartbeatFlagWindows) {
  ServoSideRig rig;
  rig.Build();
  rig.Command(0, 1.0);
  CanFrame bad = rig.CommandFrame(1, 1.0);
  bad.data[0] ^= 0x01;
  rig.sender->Write(bad);
  rig.Service();
  // Bit 3 (a command rejected) is in the next heartbeat only: its window is one heartbeat period.
  auto beats = rig.Silence(0.1);
  ASSERT_GE(beats.size(), 2u);
  EXPECT_TRUE(beats[0].error_flags & error_flags::kCommandRejected);
  EXPECT_FALSE(beats[1].error_flags & error_flags::kCommandRejected);
  // Bit 2 (command timeout) from the servo's timeout on, as long as the commands stay away.
  beats = rig.Silence(0.6);
  EXPECT_FALSE(beats.front().error_flags & error_flags::kCommandTimeout);
  EXPECT_TRUE(beats.back().error_flags & error_flags::kCommandTimeout);
  rig.Command(2, 1.0);
  beats = rig.Silence(0.06);
  ASSERT_FALSE(beats.empty());
  EXPECT_FALSE(beats.back().error_flags & error_flags::kCommandTimeout);
  EXPECT_EQ(beats.back().state, ServoState::kOperational);
}

// The launcher widens its own emulator's command range (the controller may ask for more than
// the servo can do); the servo clamps at its position limit and says so in bit 0.
TEST(ServoSide, CommandsBeyondThePositionLimitAreClampedAndFlagged) {
  ServoSideRig rig;
  rig.map.servos[0].command_min_deg = -60;
  rig.map.servos[0].command_max_deg = 60;
  rig.Build();
  for (uint16_t k = 0; k < 1000; ++k) rig.Command(k, 45.0);
  EXPECT_NEAR(rig.emu->status(0).position_rad / kDegToRad, 30.0, 1e-9);
  const auto beats = rig.Silence(0.06);
  ASSERT_FALSE(beats.empty());
  EXPECT_TRUE(beats.front().error_flags & error_flags::kPositionLimited);
  // Outside its own command_range_deg a command is rejected ("range"), not clamped.
  CanFrame f = rig.CommandFrame(1000, 0.0);
  ServoChannelConfig wide = rig.map.servos[0];
  wide.command_max_deg = 100;
  ServoCodec(wide).EncodeCommand({61.0 * kDegToRad, 1000, CommandMode::kNormal}, f.data.data());
  f.data[0] = E2eCrc(rig.map.e2e, rig.map.servos[0].command, f.data.data(), f.dlc);
  rig.sender->Write(f);
  rig.Service();
  EXPECT_EQ(rig.Rejected(RejectReason::kRange), 1u);
  EXPECT_EQ(rig.emu->status(0).last_step, 999);
}

}  // namespace servo_side_test
}  // namespace hgv::can
