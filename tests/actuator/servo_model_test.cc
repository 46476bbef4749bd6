// Servo loop 40/(s+40) with limits, against the analytic first-order response and hand arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "hgv/actuator/servo_model.h"
#include "hgv/units.h"

namespace hgv::actuator {
namespace servo_model_test {

TEST(ServoStep, SmallStepFollowsFirstOrderLag) {
  const ServoParams params;
  ServoState s;
  const double ref = 0.5 * kDegToRad;  // peak rate 40 * 0.5 deg/s = 20 deg/s, far below the limit
  const double dt = 1e-3;
  for (int k = 1; k <= 100; ++k) {
    const ServoStepResult r = ServoStep(s, ref, params, dt);
    s = r.state;
    EXPECT_FALSE(r.rate_limited);
    const double t = k * dt;
    EXPECT_NEAR(s.position_rad, ref * (1.0 - std::exp(-40.0 * t)), 1e-12) << t;
  }
}

TEST(ServoStep, LargeStepIsRateLimited) {
  const ServoParams params;  // 200 deg/s
  ServoState s;
  const double dt = 1e-3;
  for (int k = 0; k < 50; ++k) s = ServoStep(s, 25.0 * kDegToRad, params, dt).state;
  // Initial unlimited rate 40 * 25 deg = 1000 deg/s > 200: 50 ms at 200 deg/s = 10 deg.
  EXPECT_NEAR(s.position_rad, 10.0 * kDegToRad, 1e-9);
  EXPECT_NEAR(s.rate_radps, 200.0 * kDegToRad, 1e-9);
}

TEST(ServoStep, PositionLimitHolds) {
  ServoParams params;
  params.rate_limit_radps = 1e6;
  ServoState s;
  for (int k = 0; k < 2000; ++k) s = ServoStep(s, 45.0 * kDegToRad, params, 1e-3).state;
  EXPECT_DOUBLE_EQ(s.position_rad, 30.0 * kDegToRad);
}

TEST(ActuatorSet, RecordsSaturationTime) {
  ServoParams params;
  params.rate_limit_radps = 1e6;
  ActuatorSet set(params, {SurfaceFault{}, SurfaceFault{}, SurfaceFault{}});
  const double dt = 1e-3;
  double t = 0.0;
  // Elevator commanded to 40 deg for 1 s: the lag reaches 30 deg when 1 - e^{-40 t} = 0.75,
  // t = ln 4 / 40 = 34.66 ms; from then on it is position-limited for the rest of the second.
  for (int k = 0; k < 1000; ++k, t += dt) set.Step({0.0, 40.0 * kDegToRad, 0.0}, t, dt);
  const double expected_s = 1.0 - std::log(4.0) / 40.0;
  EXPECT_NEAR(set.saturation()[1].position_limited_s, expected_s, 2e-3);
  EXPECT_NEAR(set.saturation()[1].first_saturation_s, std::log(4.0) / 40.0, 2e-3);
  EXPECT_EQ(set.saturation()[0].position_limited_s, 0.0);
  EXPECT_LT(set.saturation()[0].first_saturation_s, 0.0);
}

TEST(ActuatorSet, GainBiasFaultSettlesAtFaultyReference) {
  ServoParams params;
  std::array<SurfaceFault, 3> faults{};
  faults[2].mode = FaultMode::kGainBias;
  faults[2].gain = PiecewiseRamp{1.0, 0.5, 0.5, 1.0, 1.0};
  faults[2].bias_rad = PiecewiseRamp{0.0, 2.0 * kDegToRad, 2.0 * kDegToRad, 1.0, 1.0};
  ActuatorSet set(params, faults);
  const double dt = 1e-3;
  double t = 0.0;
  for (int k = 0; k < 3000; ++k, t += dt) set.Step({0.0, 0.0, 4.0 * kDegToRad}, t, dt);
  // 0.5 * 4 + 2 = 4 deg after the fault at 1 s, settled after 2 s (80 time constants).
  EXPECT_NEAR(set.positions_rad()[2], 4.0 * kDegToRad, 1e-9);
  EXPECT_NEAR(set.applied_faults()[2].gain, 0.5, 1e-12);
  EXPECT_TRUE(set.applied_faults()[2].active);
}

TEST(ActuatorSet, StuckSurfaceIgnoresCommands) {
  std::array<SurfaceFault, 3> faults{};
  faults[0].mode = FaultMode::kStuck;
  faults[0].t_start_s = 0.5;
  ActuatorSet set(ServoParams{}, faults);
  const double dt = 1e-3;
  double t = 0.0;
  for (int k = 0; k < 500; ++k, t += dt) set.Step({3.0 * kDegToRad, 0.0, 0.0}, t, dt);
  const double at_fault = set.positions_rad()[0];
  for (int k = 0; k < 500; ++k, t += dt) set.Step({-8.0 * kDegToRad, 0.0, 0.0}, t, dt);
  EXPECT_NEAR(at_fault, 3.0 * kDegToRad, 1e-6);
  EXPECT_DOUBLE_EQ(set.positions_rad()[0], at_fault);
}

TEST(ActuatorSet, FloatingSurfaceTrailsToZero) {
  std::array<SurfaceFault, 3> faults{};
  faults[1].mode = FaultMode::kFloating;
  faults[1].t_start_s = 0.5;
  faults[1].floating_time_constant_s = 0.1;
  ActuatorSet set(ServoParams{}, faults);
  const double dt = 1e-3;
  double t = 0.0;
  for (int k = 0; k < 500; ++k, t += dt) set.Step({0.0, 5.0 * kDegToRad, 0.0}, t, dt);
  const double at_fault = set.positions_rad()[1];
  for (int k = 0; k < 100; ++k, t += dt) set.Step({0.0, 5.0 * kDegToRad, 0.0}, t, dt);
  // One time constant later: e^{-1} of the position at the fault, whatever is commanded.
  EXPECT_NEAR(set.positions_rad()[1], at_fault * std::exp(-1.0), 1e-6);
}

TEST(ActuatorSet, NonFiniteCommandHoldsPosition) {
  ActuatorSet set(ServoParams{}, {SurfaceFault{}, SurfaceFault{}, SurfaceFault{}});
  for (int k = 0; k < 100; ++k) set.Step({0.0, 1.0 * kDegToRad, 0.0}, k * 1e-3, 1e-3);
  const double before = set.positions_rad()[1];
  set.Step({0.0, std::nan(""), 0.0}, 0.1, 1e-3);
  EXPECT_DOUBLE_EQ(set.positions_rad()[1], before);
}

}  // namespace servo_model_test
}  // namespace hgv::actuator
