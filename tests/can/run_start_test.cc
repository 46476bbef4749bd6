// A run starts from a verified state (issue 14 item 1), on the in-memory bus with the emulator
// as an actuator that persists across runs: a new bridge drives it back to the initial position
// with run-start commands, and the second run's feedback equals the first run's.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "can_rig.h"
#include "hgv/can/run_start.h"

namespace hgv::can {
namespace run_start_test {

using std::chrono::nanoseconds;
using test::Deg3;
using test::Rig;

// A new bridge process on the same bus: its E2E counters start at 0, it knows nothing.
void NewBridge(Rig& rig) {
  rig.bridge.reset();
  auto b = rig.hub.Attach("bridge");
  rig.bridge_bus = b.get();
  rig.bridge = std::make_unique<CanServoBridge>(rig.map, std::move(b));
  rig.bridge->Configure();
  rig.bridge->Activate();
  rig.Idle(0.06);  // heartbeats
}

RunStarter::Status DriveStart(Rig& rig, RunStarter& starter) {
  for (int n = 0; n < 100000 && starter.status() == RunStarter::Status::kDriving; ++n) {
    starter.Service(nanoseconds(0));
    rig.ServiceEmulator();
  }
  return starter.status();
}

// The feedback (deg) of steps 0..n-1 under a command that leaves the surfaces off neutral.
std::vector<Deg3> RunSteps(Rig& rig, int n) {
  std::vector<Deg3> out;
  for (int k = 0; k < n; ++k) {
    const double u = 6.0 * std::sin(0.01 * k) + 3.0;
    rig.Step(static_cast<uint32_t>(k), {u, -u, 2 * u});
    EXPECT_EQ(rig.bridge->Feedback()[0].step, static_cast<uint32_t>(k));
    out.push_back({rig.PositionDeg(0), rig.PositionDeg(1), rig.PositionDeg(2)});
  }
  return out;
}

TEST(RunStart, ASecondRunOnAPersistentServoRepeatsTheFirst) {
  Rig rig;
  rig.BringUp();
  RunStarter first(*rig.bridge);
  ASSERT_EQ(DriveStart(rig, first), RunStarter::Status::kReady);
  const std::vector<Deg3> run1 = RunSteps(rig, 300);
  ASSERT_GT(std::fabs(run1.back()[2]), 5.0);  // run 1 leaves the rudder far from neutral
  NewBridge(rig);  // no silence: the servo still has run 1's counters and steps
  RunStarter second(*rig.bridge);
  ASSERT_EQ(DriveStart(rig, second), RunStarter::Status::kReady) << second.failure();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(second.initial_positions_rad()[i], 0.0, 0.05 * kDegToRad);
  const std::vector<Deg3> run2 = RunSteps(rig, 300);
  for (size_t k = 0; k < run1.size(); ++k) {
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(run2[k][i], run1[k][i], 0.051) << k << " " << i;
  }
  EXPECT_EQ(rig.emu->counters(0).stale_commands, 0u);
  EXPECT_EQ(rig.emu->counters(0).commands_rejected[static_cast<int>(RejectReason::kStep)], 0u);
}

// Without the run start (as before issue 14) the second run starts where the first left off.
TEST(RunStart, WithoutItTheSecondRunStartsWhereTheFirstEnded) {
  Rig rig;
  rig.map.run_start.enabled = false;
  rig.BringUp();
  const std::vector<Deg3> run1 = RunSteps(rig, 300);
  NewBridge(rig);
  rig.Idle(0.6);  // silence: the servo takes step 0 as it is
  const std::vector<Deg3> run2 = RunSteps(rig, 10);
  EXPECT_GT(std::fabs(run2[0][2] - run1[0][2]), 5.0);
}

TEST(RunStart, ConfiguredInitialPositionIsReachedAndMeasured) {
  Rig rig;
  rig.map.servos[1].initial_deg = -4.0;
  rig.BringUp();
  RunStarter s(*rig.bridge);
  ASSERT_EQ(DriveStart(rig, s), RunStarter::Status::kReady);
  EXPECT_NEAR(s.initial_positions_rad()[1] / kDegToRad, -4.0, 0.05);
  EXPECT_NEAR(s.initial_positions_rad()[0] / kDegToRad, 0.0, 0.05);
  EXPECT_GE(s.commands_sent(), 10u);
}

TEST(RunStart, AServoThatDoesNotGetThereStopsTheStartNamingItAndItsPosition) {
  Rig rig;
  rig.BringUp();
  for (uint32_t k = 0; k < 300; ++k) rig.Step(k, {5, 5, 5});
  actuator::SurfaceFault stuck;  // stuck since ever (servo time restarts with each run)
  stuck.mode = actuator::FaultMode::kStuck;
  stuck.t_start_s = -1e9;
  rig.emu->SetFault(2, stuck);
  NewBridge(rig);
  RunStarter s(*rig.bridge);
  ASSERT_EQ(DriveStart(rig, s), RunStarter::Status::kFailed);
  EXPECT_NE(s.failure().find("rudder at 5.00 deg"), std::string::npos) << s.failure();
  EXPECT_EQ(s.failure().find("aileron"), std::string::npos) << s.failure();
  EXPECT_EQ(s.commands_sent(), static_cast<uint32_t>(rig.map.run_start.max_commands));
}

TEST(RunStart, AServoThatDoesNotAnswerStopsTheStartNamingIt) {
  Rig rig;
  rig.emulated = 0x3;
  rig.Build();
  // The rudder sends heartbeats but never sees a command: a servo that ignores them.
  auto deaf_bus = rig.hub.Attach("deaf");
  deaf_bus->Open();
  ServoEmulator deaf(rig.map, rig.emu_config, *deaf_bus, 0x4);
  deaf.Start();
  RunStarter s(*rig.bridge);
  for (int n = 0; n < 3000 && s.status() == RunStarter::Status::kDriving; ++n) {
    deaf.Service();
    while (deaf_bus->pending() > 0) deaf_bus->Read(nanoseconds(0));
    rig.ServiceEmulator();
    s.Service(nanoseconds(0));
    rig.clock.Advance(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(s.status(), RunStarter::Status::kFailed);
  EXPECT_NE(s.failure().find("rudder (no answer)"), std::string::npos) << s.failure();
  EXPECT_EQ(s.failure().find("aileron"), std::string::npos) << s.failure();
}

TEST(RunStart, AFreeRunningServoIsDrivenThereToo) {
  Rig rig;
  rig.emu_config.clock = EmulatorClock::kRealtime;
  rig.BringUp();
  for (int k = 0; k < 200; ++k) {
    rig.bridge->SendCommand(static_cast<uint32_t>(k), test::Rad({8, 8, 8}));
    rig.clock.Advance(std::chrono::milliseconds(1));
    rig.ServiceEmulator();
    rig.bridge->Poll(nanoseconds(0));
  }
  RunStarter s(*rig.bridge);
  for (int n = 0; n < 100000 && s.status() == RunStarter::Status::kDriving; ++n) {
    s.Service(nanoseconds(0));
    rig.clock.Advance(std::chrono::microseconds(500));
    rig.ServiceEmulator();
  }
  ASSERT_EQ(s.status(), RunStarter::Status::kReady)
      << s.Progress() << " " << BridgeStateName(rig.bridge->state()) << " "
      << rig.bridge->failsafe_causes() << " fb step " << rig.bridge->Feedback()[0].step;
  EXPECT_NEAR(rig.emu->status(0).position_rad / kDegToRad, 0.0, 0.05);
}

}  // namespace run_start_test
}  // namespace hgv::can
