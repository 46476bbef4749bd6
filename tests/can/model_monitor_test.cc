// Issue 14 item 4: each lockstep step's feedback against the configured servo model. The
// built-in emulator (the same model) never diverges; a servo with another bandwidth, or one with
// a fault the model does not know, is counted from the first step it differs by more than the
// tolerance, and named.

#include <gtest/gtest.h>

#include <cmath>

#include "can_rig.h"
#include "hgv/can/model_monitor.h"

namespace hgv::can {
namespace model_monitor_test {

using test::Rig;

ModelCheckResult RunAgainstModel(Rig& rig, const actuator::ServoParams& model,
                                 const std::array<actuator::SurfaceFault, 3>& model_faults,
                                 int steps) {
  ModelMonitor monitor(rig.map.model_check, model, model_faults, rig.map.timing.command_period_s,
                       rig.emu_config.servo_period_s);
  for (int k = 0; k < steps; ++k) {
    const double u = 8.0 * std::sin(0.02 * k);
    rig.Step(static_cast<uint32_t>(k), {u, -u, 25.0 * (k % 400 < 200 ? 1 : -1)});
    const auto& fb = rig.bridge->Feedback();
    monitor.Check(static_cast<uint64_t>(k), rig.bridge->sent_deflections_rad(),
                  {fb[0].position_rad, fb[1].position_rad, fb[2].position_rad});
  }
  return monitor.result();
}

TEST(ModelMonitor, TheBuiltInEmulatorFollowsTheConfiguredModel) {
  Rig rig;
  rig.BringUp();
  const ModelCheckResult r = RunAgainstModel(rig, rig.emu_config.params, {}, 2000);
  EXPECT_FALSE(r.Diverged()) << r.Describe();
  EXPECT_EQ(r.steps, 2000u);
  for (int i = 0; i < 3; ++i) EXPECT_LE(r.max_error_deg[i], 0.0051) << i;  // half a bit
}

TEST(ModelMonitor, AServoOfAnotherBandwidthIsCountedAndNamed) {
  Rig rig;
  rig.emu_config.params.bandwidth_radps = 30.0;  // the real servo
  rig.BringUp();
  actuator::ServoParams configured;  // the paper's 40 rad/s
  const ModelCheckResult r = RunAgainstModel(rig, configured, {}, 2000);
  ASSERT_TRUE(r.Diverged());
  EXPECT_GT(r.divergent_steps[0], 100u);
  EXPECT_GT(r.max_error_deg[2], 0.5);
  EXPECT_NE(r.Describe().find(" at step "), std::string::npos) << r.Describe();
}

TEST(ModelMonitor, AServoSideFaultIsPartOfTheModel) {
  actuator::SurfaceFault half;
  half.mode = actuator::FaultMode::kGainBias;
  half.gain = {0.5, 0.5, 0.5, 0.0, 0.0};
  Rig rig;
  rig.emu_config.profiles.push_back({"half", {half, half, half}});
  rig.emu_config.initial_profile = 1;
  rig.BringUp();
  EXPECT_FALSE(RunAgainstModel(rig, rig.emu_config.params, {half, half, half}, 1000).Diverged());
  Rig unknown;  // the same servo, the model without the fault
  unknown.emu_config = rig.emu_config;
  unknown.BringUp();
  const ModelCheckResult r = RunAgainstModel(unknown, unknown.emu_config.params, {}, 1000);
  ASSERT_TRUE(r.Diverged());
  EXPECT_EQ(r.first_surface, 0);
}

}  // namespace model_monitor_test
}  // namespace hgv::can
