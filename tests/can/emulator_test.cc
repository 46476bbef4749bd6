// The servo emulator through the bridge on the in-memory bus: the faults of eqs. (41)-(43) in the
// feedback (against the paper's formulas written out here), faults changed at run time, the
// shared model's rate limit, the servo's own fail-safe, and rejected command frames.

#include <gtest/gtest.h>

#include "can_rig.h"
#include "hgv/can/e2e.h"
#include "hgv/units.h"

namespace hgv::can {
namespace emulator_test {

using std::chrono::nanoseconds;
using test::Rig;

// Eqs. (41)-(43) as printed in the paper (rho in degrees).
double Lambda(int i, double t) {
  const double end[] = {0.3, 0.2, 0.2};
  if (t < 4) return 1.0;
  if (t >= 9) return 0.7 - end[i];
  return 0.7 - (t - 4) / 5 * end[i];
}
double RhoDeg(int i, double t) {
  const double start[] = {5, -9, 9}, slope[] = {4, 18, -19};
  if (t < 4) return 0.0;
  if (t >= 9) return start[i] + slope[i];
  return start[i] + (t - 4) / 5 * slope[i];
}

TEST(Emulator, PaperFaultsShowInTheFeedbackAsTheProfileSays) {
  Rig rig;
  rig.map.timing.command_period_s = 0.01;
  rig.emu_config.profiles.push_back({"paper", actuator::PaperFaults()});
  rig.emu_config.initial_profile = 1;
  rig.BringUp();
  const double u = 5.0, T = 0.01, tau = 1.0 / 40.0;
  for (uint32_t k = 0; k < 1200; ++k) {
    rig.Step(k, {u, u, u});
    const double t = (k + 1) * T;  // feedback of step k: the position at t_(k+1)
    const int rounded = static_cast<int>(std::lround(t * 100));
    if (rounded == 350 || rounded == 650 || rounded == 850 || rounded == 1200) {
      for (int i = 0; i < 3; ++i) {
        // Past the transients the 40/(s+40) lag trails a ramp by tau: x(t) = u_F(t - tau).
        const double expected = rounded == 1200 ? Lambda(i, t) * u + RhoDeg(i, t)
                                                : Lambda(i, t - tau) * u + RhoDeg(i, t - tau);
        EXPECT_NEAR(rig.PositionDeg(i), expected, 0.02) << "surface " << i << " t " << t;
      }
    }
  }
  // At 12 s: 0.4 x 5 + 9 = 11, 0.5 x 5 + 9 = 11.5, 0.5 x 5 - 10 = -7.5 deg.
  EXPECT_NEAR(rig.PositionDeg(0), 11.0, 0.0051);
  EXPECT_NEAR(rig.PositionDeg(1), 11.5, 0.0051);
  EXPECT_NEAR(rig.PositionDeg(2), -7.5, 0.0051);
  rig.Idle(0.06);  // a heartbeat
  const double gain[] = {0.4, 0.5, 0.5}, bias[] = {9, 9, -10};
  for (int i = 0; i < 3; ++i) {
    const HeartbeatMessage& h = rig.bridge->Feedback()[i].heartbeat;
    EXPECT_EQ(h.fault, ActiveFault::kGainBias);
    EXPECT_NEAR(h.gain, gain[i], 0.0025);
    EXPECT_NEAR(h.bias_rad / kDegToRad, bias[i], 0.005);
  }
}

TEST(Emulator, FaultCommandFrameChangesTheFaultWhileRunning) {
  Rig rig;
  rig.map.timing.command_period_s = 0.01;
  rig.BringUp();
  for (uint32_t k = 0; k < 100; ++k) rig.Step(k, {6, 6, 6});
  EXPECT_NEAR(rig.PositionDeg(2), 6.0, 0.0051);
  FaultCommandMessage f{FaultAction::kGainBias, 0, 0.5, 2.0 * kDegToRad};
  ASSERT_TRUE(rig.bridge->SendFaultCommand(2, f));
  for (uint32_t k = 100; k < 300; ++k) rig.Step(k, {6, 6, 6});
  EXPECT_NEAR(rig.PositionDeg(2), 0.5 * 6 + 2, 0.0051);  // u_F = lambda u + rho, eq. (14)
  EXPECT_NEAR(rig.PositionDeg(0), 6.0, 0.0051);
  rig.Idle(0.06);
  const HeartbeatMessage& h = rig.bridge->Feedback()[2].heartbeat;
  EXPECT_EQ(h.fault, ActiveFault::kGainBias);
  EXPECT_NEAR(h.gain, 0.5, 1e-9);
  EXPECT_NEAR(h.bias_rad / kDegToRad, 2.0, 1e-9);
  ASSERT_TRUE(rig.bridge->SendFaultCommand(2, {FaultAction::kClear, 0, 1.0, 0.0}));
  for (uint32_t k = 300; k < 500; ++k) rig.Step(k, {6, 6, 6});
  EXPECT_NEAR(rig.PositionDeg(2), 6.0, 0.0051);
}

TEST(Emulator, StuckFaultFreezesTheSurface) {
  Rig rig;
  rig.map.timing.command_period_s = 0.01;
  rig.BringUp();
  for (uint32_t k = 0; k < 100; ++k) rig.Step(k, {4, 4, 4});
  const double at = rig.PositionDeg(1);
  rig.bridge->SendFaultCommand(1, {FaultAction::kStuck, 0, 1.0, 0.0});
  for (uint32_t k = 100; k < 200; ++k) rig.Step(k, {-8, -8, -8});
  EXPECT_DOUBLE_EQ(rig.PositionDeg(1), at);
  EXPECT_NEAR(rig.PositionDeg(0), -8.0, 0.0051);
  rig.Idle(0.06);
  EXPECT_EQ(rig.bridge->Feedback()[1].heartbeat.fault, ActiveFault::kStuck);
}

TEST(Emulator, ProfileSelectedByIndex) {
  Rig rig;
  rig.map.timing.command_period_s = 0.01;
  actuator::SurfaceFault half;
  half.mode = actuator::FaultMode::kGainBias;
  half.gain = {1.0, 0.5, 0.5, 0.0, 0.0};
  rig.emu_config.profiles.push_back({"half", {half, half, half}});
  rig.BringUp();
  rig.bridge->SendFaultCommand(0, {FaultAction::kProfile, 1, 0.0, 0.0});
  for (uint32_t k = 0; k < 100; ++k) rig.Step(k, {8, 8, 8});
  EXPECT_NEAR(rig.PositionDeg(0), 4.0, 0.0051);
  EXPECT_NEAR(rig.PositionDeg(1), 8.0, 0.0051);  // only the addressed servo
  rig.bridge->SendFaultCommand(0, {FaultAction::kProfile, 7, 0.0, 0.0});  // no such profile
  rig.ServiceEmulator();
  EXPECT_EQ(rig.emu->counters(0).commands_rejected[static_cast<int>(RejectReason::kRange)], 1u);
}

TEST(Emulator, RateLimitOfTheSharedModel) {
  Rig rig;
  rig.map.timing.command_period_s = 0.01;
  rig.BringUp();
  rig.Step(0, {30, 0, 0});
  // The lag asks for 30 x 40 = 1200 deg/s; the limit is 200 deg/s: 2.00 deg after 10 ms.
  EXPECT_NEAR(rig.PositionDeg(0), 2.0, 0.0051);
  EXPECT_NEAR(rig.bridge->Feedback()[0].rate_radps / kDegToRad, 200.0, 0.051);
  rig.Idle(0.06);
  EXPECT_TRUE(rig.bridge->Feedback()[0].heartbeat.error_flags & error_flags::kRateLimited);
  EXPECT_FALSE(rig.bridge->Feedback()[1].heartbeat.error_flags & error_flags::kRateLimited);
}

TEST(Emulator, ServoGoesToItsOwnFailSafeWhenCommandsStop) {
  Rig rig;
  rig.emu_config.clock = EmulatorClock::kRealtime;
  rig.emu_config.command_timeout_mode = FailSafeMode::kNeutral;
  rig.BringUp();
  for (int k = 0; k < 300; ++k) {  // 0.3 s at 1 kHz of free-running servo time
    rig.bridge->SendCommand(static_cast<uint32_t>(k), test::Rad({10, 10, 10}));
    rig.clock.Advance(std::chrono::milliseconds(1));
    rig.ServiceEmulator();
    rig.bridge->Poll(nanoseconds(0));
  }
  EXPECT_NEAR(rig.emu->status(0).position_rad / kDegToRad, 10.0 * (1 - std::exp(-40 * 0.3)), 0.05);
  EXPECT_EQ(rig.emu->status(0).state, ServoState::kOperational);
  // The bridge is gone: nothing polls it, nothing is sent.
  for (int k = 0; k < 1000; ++k) {
    rig.clock.Advance(std::chrono::milliseconds(1));
    rig.emu->Service();
  }
  EXPECT_EQ(rig.emu->status(0).state, ServoState::kFailSafeNeutral);
  EXPECT_EQ(rig.emu->counters(0).command_timeouts, 1u);
  // 0.5 s timeout, then 0.5 s towards neutral: 10 x exp(-40 x 0.5) ~ 0.
  EXPECT_NEAR(rig.emu->status(0).position_rad / kDegToRad, 0.0, 0.01);
}

TEST(Emulator, RejectsCorruptedCommandFramesAndSaysSoInItsHeartbeat) {
  Rig rig;
  rig.BringUp();
  rig.Step(0, {1, 1, 1});
  rig.Sniffed(0);
  CanFrame bad = rig.last_seen.at(rig.map.servos[0].command.can_id);
  bad.data[2] ^= 0x40;  // deflection changed, CRC not
  rig.sniffer->Write(bad);
  rig.ServiceEmulator();
  EXPECT_EQ(rig.emu->counters(0).commands_rejected[static_cast<int>(RejectReason::kCrc)], 1u);
  EXPECT_EQ(rig.emu->counters(0).commands_accepted, 1u);
  rig.Idle(0.06);
  EXPECT_TRUE(rig.bridge->Feedback()[0].heartbeat.error_flags & error_flags::kCommandRejected);
  EXPECT_FALSE(rig.bridge->Feedback()[1].heartbeat.error_flags & error_flags::kCommandRejected);
}

TEST(EmulatorNames, ClockBothWays) {
  EXPECT_STREQ(EmulatorClockName(EmulatorClock::kLockstep), "lockstep");
  EXPECT_STREQ(EmulatorClockName(EmulatorClock::kRealtime), "realtime");
  EXPECT_EQ(ParseEmulatorClock("lockstep"), EmulatorClock::kLockstep);
  EXPECT_EQ(ParseEmulatorClock("realtime"), EmulatorClock::kRealtime);
  EXPECT_FALSE(ParseEmulatorClock("real-time").has_value());
  EXPECT_STREQ(EmulatorClockName(static_cast<EmulatorClock>(9)), "unknown");
}

}  // namespace emulator_test
}  // namespace hgv::can
