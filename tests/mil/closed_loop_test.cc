// Closed loop on config/paper.yaml: the paper's claim (the proposed FTC beats the comparison in every
// channel), reproducibility, and the Monte Carlo's independence from the thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "hgv/mil/closed_loop.h"
#include "hgv/mil/monte_carlo.h"
#include "hgv/units.h"

namespace hgv::bench {
namespace closed_loop_test {

const ScenarioConfig& Paper() {
  static const ScenarioConfig c =
      LoadScenarioConfig(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
  return c;
}

TEST(ClosedLoop, ProposedBeatsComparisonInEveryChannel) {
  const RunResult p = RunClosedLoop(Paper(), DefaultRunOptions(Paper(), ControllerKind::kProposed));
  const RunResult b = RunClosedLoop(Paper(), DefaultRunOptions(Paper(), ControllerKind::kBaseline));
  ASSERT_FALSE(p.diverged);
  ASSERT_FALSE(b.diverged);
  EXPECT_DOUBLE_EQ(p.simulated_s, 20.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(p.sigma_deg[i], b.sigma_deg[i]) << "channel " << i;
    // The proposed controller tracks to within a degree RMS through the faults.
    EXPECT_LT(p.sigma_deg[i], 1.0) << "channel " << i;
  }
  // The recorded faults are the configured profile (eq. 41 at t = 12 s: lambda_1 = 0.4).
  const HistorySample& late = p.history[1200];
  EXPECT_NEAR(late.t_s, 12.0, 1e-9);
  EXPECT_NEAR(late.fault_gain[0], 0.4, 1e-12);
}

// Pitching up at 900 deg/s from alpha = 89.5 deg: within the first 1 ms step alpha passes
// 89.5 + 0.9 = 90.4 deg (the rate hardly changes in 1 ms), beyond the 90 deg limit. The run must
// stop there, at t = one control period, and say which limit it broke.
TEST(ClosedLoop, ADivergenceAtTheFirstStepStopsTheRunAndNamesTheLimit) {
  ScenarioConfig c = Paper();
  c.initial_state.x[plant::kAlpha] = 89.5 * kDegToRad;
  c.initial_state.x[plant::kQ] = 900.0 * kDegToRad;
  RunOptions o = DefaultRunOptions(c, ControllerKind::kProposed);
  o.record_history = false;
  const RunResult r = RunClosedLoop(c, o);
  ASSERT_TRUE(r.diverged);
  EXPECT_DOUBLE_EQ(r.diverged_at_s, c.steps.control_period_s);
  EXPECT_EQ(r.control_steps, 1u);
  EXPECT_EQ(r.diverged_reason, "|alpha| > 90 deg");
}

TEST(ClosedLoop, SameSeedSameResultOtherSeedOtherNoise) {
  RunOptions o = DefaultRunOptions(Paper(), ControllerKind::kProposed);
  o.record_history = false;
  const RunResult a = RunClosedLoop(Paper(), o);
  const RunResult b = RunClosedLoop(Paper(), o);
  o.noise_seed = 99;
  const RunResult c = RunClosedLoop(Paper(), o);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.sigma_deg[i], b.sigma_deg[i]);
    EXPECT_NE(a.sigma_deg[i], c.sigma_deg[i]);
  }
}

TEST(ClosedLoop, NoiseFreeNominalPlantWithoutFaultsTracksClosely) {
  ScenarioConfig c = Paper();
  c.noise.enabled = false;
  for (auto& f : c.faults) f = actuator::SurfaceFault{};
  c.duration_s = 8.0;
  RunOptions o = DefaultRunOptions(c, ControllerKind::kProposed);
  o.uncertainty = plant::ModelUncertainty{};
  const RunResult r = RunClosedLoop(c, o);
  ASSERT_FALSE(r.diverged);
  for (int i = 0; i < 3; ++i) EXPECT_LT(r.sigma_deg[i], 0.2) << i;
}

TEST(MonteCarlo, ResultDoesNotDependOnThreadCount) {
  ScenarioConfig c = Paper();
  c.duration_s = 3.0;
  const MonteCarloSummary one = RunMonteCarlo(c, 4, 7, 1);
  const MonteCarloSummary two = RunMonteCarlo(c, 4, 7, 2);
  ASSERT_EQ(one.runs.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(one.runs[i].noise_seed, two.runs[i].noise_seed);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_EQ(one.runs[i].proposed.sigma_deg[ch], two.runs[i].proposed.sigma_deg[ch]);
      EXPECT_EQ(one.runs[i].baseline.sigma_deg[ch], two.runs[i].baseline.sigma_deg[ch]);
    }
  }
  // The bootstrap interval is seeded from the Monte Carlo seed, not from the schedule of threads,
  // and holds the median.
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_EQ(one.improvement_median_ci_pct[ch].low, two.improvement_median_ci_pct[ch].low);
    EXPECT_EQ(one.improvement_median_ci_pct[ch].high, two.improvement_median_ci_pct[ch].high);
    EXPECT_LE(one.improvement_median_ci_pct[ch].low, one.improvement_median_pct[ch]);
    EXPECT_GE(one.improvement_median_ci_pct[ch].high, one.improvement_median_pct[ch]);
  }
  // Each run draws its own dispersions inside the configured [0.8, 1.2].
  EXPECT_NE(one.runs[0].uncertainty.Cm_factor, one.runs[1].uncertainty.Cm_factor);
  for (const auto& run : one.runs) {
    EXPECT_GE(run.uncertainty.mass_factor, 0.8);
    EXPECT_LE(run.uncertainty.mass_factor, 1.2);
  }
}

// paper-attitude.yaml: its single run's factors do not cancel in the moment equations, so the
// attitude dynamics differ from the nominal: the baseline's sigma moves against paper.yaml's.
TEST(ClosedLoop, AttitudeScenarioDisturbsTheMomentEquations) {
  const ScenarioConfig c =
      LoadScenarioConfig(std::string(HGV_SOURCE_DIR) + "/config/paper-attitude.yaml");
  EXPECT_EQ(c.name, "paper-attitude");
  const plant::ModelUncertainty& u = c.uncertainty;
  EXPECT_GT(std::abs(u.Cm_factor / u.Iyy_factor - 1.0), 0.2);  // 0.8/1.15
  EXPECT_DOUBLE_EQ(c.monte_carlo.Ixx.min, 0.7);
  ScenarioConfig shorter = c, paper = Paper();
  shorter.duration_s = paper.duration_s = 6.0;
  RunOptions o = DefaultRunOptions(shorter, ControllerKind::kBaseline);
  o.record_history = false;
  const RunResult disturbed = RunClosedLoop(shorter, o);
  RunOptions op = DefaultRunOptions(paper, ControllerKind::kBaseline);
  op.record_history = false;
  const RunResult cancelling = RunClosedLoop(paper, op);
  ASSERT_FALSE(disturbed.diverged);
  EXPECT_GT(std::abs(disturbed.sigma_deg[1] / cancelling.sigma_deg[1] - 1.0), 0.01);
}

}  // namespace closed_loop_test
}  // namespace hgv::bench
