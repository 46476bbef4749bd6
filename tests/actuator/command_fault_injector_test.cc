// Fault injection on the command path against the servo-side injection of the model-in-the-loop
// runner: for gain/bias faults, a healthy ActuatorSet driven by the injector's u_F must follow the
// faulty ActuatorSet driven by u, bit for bit (eq. (14) then 40/(s+40), limits included). Also what
// the command path refuses, and the acknowledgement against eqs. (41)-(43) by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "hgv/actuator/command_fault_injector.h"
#include "hgv/actuator/servo_model.h"
#include "hgv/units.h"

namespace hgv::actuator {
namespace command_fault_injector_test {

TEST(CommandFaultInjector, OffUnlessConfigured) {
  CommandFaultInjector injector;
  const std::array<double, 3> u{0.1, -0.2, 0.3};
  EXPECT_EQ(injector.Apply(u, 10.0, {0.5, 0.5, 0.5}), u);
  for (const AppliedFault& a : injector.Applied(10.0)) {
    EXPECT_EQ(a.mode, FaultMode::kNone);
    EXPECT_FALSE(a.active);
  }
}

TEST(CommandFaultInjector, PaperFaultsOnTheCommandPathEqualServoSideFaultsBitForBit) {
  const ServoParams params;  // +-30 deg, +-200 deg/s: the limits are hit below
  const auto faults = PaperFaults();
  ActuatorSet servo_side(params, faults);
  ActuatorSet healthy(params, {});
  CommandFaultInjector injector;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(injector.Set(i, faults[i]), "");

  // 45 deg sines (beyond the position limit) with noise; the 4 s jumps of the biases are faster
  // than the rate limit.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise_deg(0.0, 1.0);
  const double dt = 0.001;
  int limited_steps = 0;
  for (int k = 0; k < 12000; ++k) {
    const double t = k * dt;
    Eigen::Vector3d u;
    for (int i = 0; i < 3; ++i) {
      u[i] = (45.0 * std::sin(kPi * t + 2.0 * i) + noise_deg(rng)) * kDegToRad;
    }
    const Eigen::Vector3d p = healthy.positions_rad();
    const std::array<double, 3> uf = injector.Apply({u[0], u[1], u[2]}, t, {p[0], p[1], p[2]});
    const Eigen::Vector3d a = servo_side.Step(u, t, dt);
    const Eigen::Vector3d b = healthy.Step(Eigen::Vector3d(uf[0], uf[1], uf[2]), t, dt);
    ASSERT_EQ(a, b) << "step " << k;
    if (a.cwiseAbs().maxCoeff() >= params.position_limit_rad) ++limited_steps;
  }
  EXPECT_GT(limited_steps, 0) << "the position limit was never exercised";
  for (const SaturationRecord& s : servo_side.saturation()) EXPECT_GT(s.rate_limited_s, 0.0);
}

TEST(CommandFaultInjector, AcknowledgesEquations41To43) {
  CommandFaultInjector injector;
  const auto faults = PaperFaults();
  for (int i = 0; i < 3; ++i) ASSERT_EQ(injector.Set(i, faults[i]), "");
  // By hand at 6.5 s: lambda = 0.7 - 0.5 * 0.3 = 0.55 (aileron), rho_2 = -9 + 0.5 * 18 = 0 deg.
  const auto applied = injector.Applied(6.5);
  EXPECT_NEAR(applied[0].gain, 0.55, 1e-12);
  EXPECT_NEAR(applied[1].bias_rad, 0.0, 1e-12);
  EXPECT_TRUE(applied[2].active);
  // u_F = 0.6 * 2 deg - 0.5 deg for the rudder at 6.5 s.
  EXPECT_NEAR(injector.Apply({0, 0, 2.0 * kDegToRad}, 6.5, {0, 0, 0})[2],
              (0.6 * 2.0 - 0.5) * kDegToRad, 1e-15);
  EXPECT_FALSE(injector.Applied(3.0)[0].active);
}

TEST(CommandFaultInjector, NonFiniteCommandPassesUnchanged) {
  CommandFaultInjector injector;
  ASSERT_EQ(injector.Set(0, PaperFaults()[0]), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto out = injector.Apply({nan, 0.0, 0.0}, 5.0, {0.0, 0.0, 0.0});
  EXPECT_TRUE(std::isnan(out[0]));
}

// A stuck surface (where it is) on the command path: the command becomes the position measured at
// t_start. Against ActuatorSet's stuck surface, bit for bit, while the other two surfaces carry the
// paper's faults; and the stuck surface really stays put while its command keeps moving.
TEST(CommandFaultInjector, StuckOnTheCommandPathEqualsAStuckServoBitForBit) {
  std::array<SurfaceFault, 3> faults = PaperFaults();
  faults[1] = SurfaceFault{};
  faults[1].mode = FaultMode::kStuck;
  faults[1].t_start_s = 4.0;
  const ServoParams params;
  ActuatorSet servo_side(params, faults);
  ActuatorSet healthy(params, {});
  CommandFaultInjector injector;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(injector.Set(i, faults[i]), "");
  const double dt = 0.001;
  double stuck_at = 0.0;
  for (int k = 0; k < 8000; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d u(10.0 * kDegToRad * std::sin(t), 20.0 * kDegToRad * std::sin(2.0 * t),
                            -5.0 * kDegToRad * std::cos(t));
    const Eigen::Vector3d p = healthy.positions_rad();
    const std::array<double, 3> uf = injector.Apply({u[0], u[1], u[2]}, t, {p[0], p[1], p[2]});
    const Eigen::Vector3d a = servo_side.Step(u, t, dt);
    const Eigen::Vector3d b = healthy.Step(Eigen::Vector3d(uf[0], uf[1], uf[2]), t, dt);
    ASSERT_EQ(a, b) << "step " << k;
    if (k == 4000) stuck_at = b[1];
    if (k > 4000) {
      ASSERT_EQ(b[1], stuck_at) << "step " << k;
    }
  }
  EXPECT_GT(std::abs(stuck_at), 1.0 * kDegToRad) << "stuck where it was, not at 0";
  EXPECT_TRUE(injector.Applied(5.0)[1].active);
  EXPECT_EQ(injector.Applied(5.0)[1].mode, FaultMode::kStuck);
}

TEST(CommandFaultInjector, RefusesWhatNoCommandReproducesAndBadProfilesAndKeepsTheOldFault) {
  CommandFaultInjector injector;
  const SurfaceFault paper = PaperFaults()[1];
  ASSERT_EQ(injector.Set(1, paper), "");

  SurfaceFault given;
  given.mode = FaultMode::kStuck;
  given.stuck_at_given_position = true;
  EXPECT_NE(injector.Set(1, given).find("stuck at a given position"), std::string::npos);
  SurfaceFault floating;
  floating.mode = FaultMode::kFloating;
  EXPECT_NE(injector.Set(1, floating).find("floating"), std::string::npos);

  SurfaceFault zero_gain = paper;
  zero_gain.gain.end_value = 0.0;
  EXPECT_NE(injector.Set(1, zero_gain).find("gain"), std::string::npos);
  SurfaceFault backwards = paper;
  backwards.bias_rad.t_end_s = backwards.bias_rad.t_start_s - 1.0;
  EXPECT_NE(injector.Set(1, backwards).find("bias: t_end_s"), std::string::npos);
  SurfaceFault nan_bias = paper;
  nan_bias.bias_rad.start_value = std::numeric_limits<double>::infinity();
  EXPECT_NE(injector.Set(1, nan_bias).find("not finite"), std::string::npos);
  EXPECT_NE(injector.Set(3, paper), "");

  // Every refusal left the paper fault in place.
  EXPECT_NEAR(injector.Applied(6.5)[1].gain, 0.6, 1e-12);
  EXPECT_EQ(injector.Set(1, SurfaceFault{}), "");  // clearing is always accepted
  EXPECT_FALSE(injector.Applied(6.5)[1].active);
}

}  // namespace command_fault_injector_test
}  // namespace hgv::actuator
