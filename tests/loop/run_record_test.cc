// The run record against hand computation: sigma of eq. (44) on a short series, the history's
// decimation, the measured saturation at its tolerance edges, and the "true" Delta_1, Delta_3
// against the controller's nominal model (a perfect model leaves no Delta_3).
#include <gtest/gtest.h>

#include <cmath>

#include "hgv/loop/run_record.h"
#include "hgv/units.h"
#include "loop_test_state.h"

namespace hgv::loop {
namespace run_record_test {

TEST(RunRecorder, SigmaOfAHandSeries) {
  RunRecorder record(bench::ControllerKind::kBaseline, {0.001, 0.01, false}, 3);
  const Eigen::Vector3d x1d(0.1, 0.2, 0.0);
  // Commands: the aileron steps +1 deg, the elevator -2 deg, the rudder holds.
  const Eigen::Vector3d u0(0.0, 0.0, 0.01), u1(kDegToRad, -2.0 * kDegToRad, 0.01);
  record.AddStep(x1d + Eigen::Vector3d(0.01, 0.02, 0.0), x1d, u0, false, 0);
  record.AddStep(x1d + Eigen::Vector3d(-0.03, 0.0, 0.0), x1d, u1, true, 2);
  std::array<actuator::SaturationRecord, 3> sat{};
  sat[1].rate_limited_s = 0.001;  // one of the two steps
  const bench::RunResult r = record.Result(sat, false, -1.0);
  // sigma_i = sqrt(mean e_i^2) in degrees.
  EXPECT_NEAR(r.sigma_deg[0], std::sqrt((1e-4 + 9e-4) / 2.0) * kRadToDeg, 1e-12);
  EXPECT_NEAR(r.sigma_deg[1], std::sqrt(4e-4 / 2.0) * kRadToDeg, 1e-12);
  EXPECT_EQ(r.sigma_deg[2], 0.0);
  EXPECT_EQ(r.controller, bench::ControllerKind::kBaseline);
  EXPECT_EQ(r.control_steps, 2u);
  EXPECT_DOUBLE_EQ(r.simulated_s, 0.002);
  EXPECT_EQ(r.aero_clamped_steps, 1u);
  EXPECT_EQ(r.non_finite_replaced, 2u);
  EXPECT_FALSE(r.diverged);
  EXPECT_TRUE(r.history.empty());
  // One difference: RMS = |step|; total variation |step| over 2 ms.
  EXPECT_NEAR(r.effort.chatter_rms_deg[0], 1.0, 1e-12);
  EXPECT_NEAR(r.effort.chatter_rms_deg[1], 2.0, 1e-12);
  EXPECT_EQ(r.effort.chatter_rms_deg[2], 0.0);
  EXPECT_NEAR(r.effort.total_variation_degps[1], 2.0 / 0.002, 1e-9);
  EXPECT_DOUBLE_EQ(r.effort.rate_limited_fraction[1], 0.5);
  EXPECT_EQ(r.effort.rate_limited_fraction[0], 0.0);
}

TEST(RunRecorder, SampleEveryHistoryPeriodHistoryOnlyWhenRecorded) {
  RunRecorder on(bench::ControllerKind::kProposed, {0.001, 0.01, true}, 100);
  RunRecorder off(bench::ControllerKind::kProposed, {0.001, 0.01, false}, 100);
  for (std::uint64_t k = 0; k < 30; ++k) {
    EXPECT_EQ(on.SampleDue(k), k % 10 == 0) << k;
    EXPECT_EQ(off.SampleDue(k), k % 10 == 0) << k;
  }
  // The observer errors against the truth: on a perfect model, z2 = Delta_1 + (0.1, 0, 0) and
  // z4 = (0, -0.2, 0) off a zero Delta_3 give RMS errors 0.1 and 0.2 in those channels.
  const plant::HgvModel truth(plant::VehicleParams{}, plant::ModelUncertainty{});
  const DeltaTruth deltas(truth, plant::VehicleParams{}, plant::AeroValidity{});
  StepSignals s;
  s.x = PaperInitialState();
  s.x1d_rad = s.x1_measured_rad = s.command_rad = s.deflection_rad = Eigen::Vector3d::Zero();
  s.delta1_hat =
      deltas.Evaluate(s.x, s.deflection_rad, s.command_rad).delta1 + Eigen::Vector3d(0.1, 0.0, 0.0);
  s.delta3_hat = Eigen::Vector3d(0.0, -0.2, 0.0);
  s.sliding_S = Eigen::Vector3d::Zero();
  for (RunRecorder* r : {&on, &off}) {
    r->AddSample(s, truth, deltas);
    r->AddSample(s, truth, deltas);
  }
  const bench::RunResult a = on.Result({}, false, -1.0), b = off.Result({}, false, -1.0);
  EXPECT_EQ(a.history.size(), 2u);
  EXPECT_TRUE(b.history.empty());
  for (const bench::RunResult* r : {&a, &b}) {
    EXPECT_EQ(r->observer.samples, 2);
    EXPECT_NEAR(r->observer.z2_rms_error_radps[0], 0.1, 1e-12);
    EXPECT_NEAR(r->observer.z2_rms_error_radps[1], 0.0, 1e-12);
    EXPECT_NEAR(r->observer.z4_rms_error_radps2[1], 0.2, 1e-12);
    EXPECT_NEAR(r->observer.z4_rms_error_radps2[0], 0.0, 1e-12);
  }
}

TEST(MeasuredSaturation, LimitsWithinHalfTheResolution) {
  actuator::ServoParams servo;  // +-30 deg, +-200 deg/s
  const double dt = 0.001;
  const double bit = 0.01 * kDegToRad;
  MeasuredSaturation sat(servo, dt, {bit, bit, bit});
  sat.Add(0, Eigen::Vector3d::Zero());  // step 0's positions acted over no step: not counted
  // Step 1: aileron at the position limit less 0.4 bit (counts), elevator less 0.6 bit (does not);
  // rudder moved by the rate limit's step less 0.9 bit (counts: the rate tolerance is one bit).
  const double rate_step = servo.rate_limit_radps * dt;
  sat.Add(1, Eigen::Vector3d(servo.position_limit_rad - 0.4 * bit,
                             servo.position_limit_rad - 0.6 * bit, rate_step - 0.9 * bit));
  const auto& r = sat.record();
  EXPECT_DOUBLE_EQ(r[0].position_limited_s, dt);
  EXPECT_DOUBLE_EQ(r[0].first_saturation_s, 0.0);  // over step 0
  EXPECT_DOUBLE_EQ(r[1].position_limited_s, 0.0);
  EXPECT_DOUBLE_EQ(r[2].rate_limited_s, dt);
  EXPECT_DOUBLE_EQ(r[2].position_limited_s, 0.0);
  // Aileron and elevator jumped by ~30 deg in one step: far beyond the rate limit.
  EXPECT_DOUBLE_EQ(r[0].rate_limited_s, dt);
  EXPECT_DOUBLE_EQ(r[1].rate_limited_s, dt);
  EXPECT_DOUBLE_EQ(r[1].first_saturation_s, 0.0);
}

TEST(MeasuredSaturation, UnquantizedPositionsHaveNoTolerance) {
  actuator::ServoParams servo;
  const double dt = 0.001;
  MeasuredSaturation sat(servo, dt, {0.0, 0.0, 0.0});
  // Reach the limit at the rate limit, then stay just below it, then at it.
  const double limit = servo.position_limit_rad;
  sat.Add(0, Eigen::Vector3d(limit - 1e-9, 0.0, 0.0));
  sat.Add(1, Eigen::Vector3d(limit - 1e-9, 0.0, 0.0));  // no move, 1e-9 rad below: nothing
  EXPECT_EQ(sat.record()[0].position_limited_s, 0.0);
  EXPECT_EQ(sat.record()[0].rate_limited_s, 0.0);
  EXPECT_LT(sat.record()[0].first_saturation_s, 0.0);
  sat.Add(2, Eigen::Vector3d(limit, 0.0, 0.0));  // at the limit: position-limited over step 1
  EXPECT_DOUBLE_EQ(sat.record()[0].position_limited_s, dt);
  EXPECT_DOUBLE_EQ(sat.record()[0].first_saturation_s, dt);
  EXPECT_EQ(sat.record()[0].rate_limited_s, 0.0);
}

// A perfect model (the plant flies the nominal vehicle), no faults, the surfaces where commanded:
// everything in the motion is explained by the controller's nominal model, so Delta_3 is zero to
// round-off, including at alpha 6 deg, where the zero-deflection elevon moment 2 Cm_e(0) is 40
// times Cma (a nominal f2 without it leaves ~0.1 rad/s^2 there), and with sideslip, rates and
// commands on all three surfaces (the fits are linear in each deflection).
TEST(DeltaTruth, PerfectModelWithoutFaultsLeavesNoDelta3) {
  const plant::HgvModel truth(plant::VehicleParams{}, plant::ModelUncertainty{});
  const DeltaTruth deltas(truth, plant::VehicleParams{}, plant::AeroValidity{});
  for (double alpha_deg : {2.0, 4.0, 6.0, 10.0}) {
    plant::StateVector x = PaperInitialState();
    x[plant::kAlpha] = alpha_deg * kDegToRad;
    x[plant::kMu] = 0.1;
    x[plant::kBeta] = 0.5 * kDegToRad;
    x[plant::kP] = 0.05;
    x[plant::kQ] = -0.02;
    x[plant::kR] = 0.03;
    const Eigen::Vector3d u(1.5 * kDegToRad, -4.0 * kDegToRad, 2.0 * kDegToRad);
    const Eigen::Vector3d d3 = deltas.Evaluate(x, u, u).delta3;
    // The terms that cancel are of order g2 u ~ 0.3 rad/s^2: round-off is ~1e-16 of that.
    EXPECT_LT(d3.norm(), 1e-13) << "alpha " << alpha_deg << " deg: " << d3.transpose();
  }
}

TEST(DeltaTruth, Delta1IsThePlantsF1) {
  // Delta_1 = x1_dot - g1 x2 (16) against the plant's own f1 of eq. (7), computed separately.
  plant::ModelUncertainty u;
  u.mass_factor = 0.8;
  const plant::HgvModel truth(plant::VehicleParams{}, u);
  const DeltaTruth deltas(truth, plant::VehicleParams{}, plant::AeroValidity{});
  plant::StateVector x = PaperInitialState();
  x[plant::kBeta] = 1.0 * kDegToRad;
  x[plant::kP] = 0.04;
  const Eigen::Vector3d d(0.01, -0.05, 0.02);
  const Eigen::Vector3d expected = truth.TrueDelta1(x, d);
  const Eigen::Vector3d got = deltas.Evaluate(x, d, d).delta1;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1e-14) << i;
}

TEST(DeltaTruth, AScaledRollMomentIsSeenThroughG1) {
  // Only C_l perturbed: x2_dot differs in p only, so Delta_3 = g1 [dp_dot, 0, 0]^T.
  plant::ModelUncertainty u;
  u.Cl_factor = 1.2;
  const plant::HgvModel truth(plant::VehicleParams{}, u);
  const plant::HgvModel nominal(plant::VehicleParams{}, plant::ModelUncertainty{});
  const DeltaTruth deltas(truth, plant::VehicleParams{}, plant::AeroValidity{});
  plant::StateVector x = PaperInitialState();
  x[plant::kBeta] = 1.0 * kDegToRad;  // a sideslip gives a roll moment C_l(beta)
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const double dp = truth.Derivatives(x, zero)[plant::kP] - nominal.Derivatives(x, zero)[plant::kP];
  ASSERT_NE(dp, 0.0);
  // g1 of eq. (9), first column: [cos(alpha)/cos(beta), -cos(alpha) tan(beta), sin(alpha)]...
  // taken from the nominal model rather than retyped: its own test checks it against (9).
  const Eigen::Vector3d expected =
      control::NominalModel::G1(x[plant::kAlpha], x[plant::kBeta]).col(0) * dp;
  const Eigen::Vector3d got = deltas.Evaluate(x, zero, zero).delta3;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(got[i], expected[i], 1e-12 * (1.0 + std::abs(expected[i])));
}

}  // namespace run_record_test
}  // namespace hgv::loop
