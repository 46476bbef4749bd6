// sigma (44), the improvement rate and the distribution statistics against hand computation.
#include <gtest/gtest.h>

#include <cmath>

#include "hgv/loop/run_metrics.h"

namespace hgv::bench {
namespace run_metrics_test {

constexpr double kPi = 3.14159265358979323846;

TEST(Sigma, SineHasRmsAmplitudeOverRootTwo) {
  // One full period of A sin(2 pi t / T) sampled uniformly: RMS = A / sqrt(2).
  SigmaAccumulator acc;
  const double A_rad = 2.0 * kPi / 180.0;  // 2 deg
  const int n = 10000;
  for (int k = 0; k < n; ++k) {
    const double s = std::sin(2.0 * kPi * k / n);
    acc.Add(Eigen::Vector3d(A_rad * s, 0.5 * A_rad, 0.0));
  }
  const auto sigma = acc.SigmaDeg();
  EXPECT_NEAR(sigma[0], 2.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(sigma[1], 1.0, 1e-9);  // constant 1 deg
  EXPECT_EQ(sigma[2], 0.0);
  EXPECT_EQ(acc.samples(), n);
}

TEST(Chatter, AlternatingCommandByHand) {
  // u = 0, +1, -1, +1 deg on the aileron: differences +1, -2, +2 deg; RMS sqrt(9/3) = sqrt(3),
  // total variation 5 deg over 0.5 s = 10 deg/s. A constant elevator has none.
  ChatterAccumulator acc;
  const double deg = kPi / 180.0;
  for (double a : {0.0, 1.0, -1.0, 1.0}) acc.Add(Eigen::Vector3d(a * deg, 3.0 * deg, 0.0));
  EXPECT_NEAR(acc.RmsStepDeg()[0], std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(acc.TotalVariationDegps(0.5)[0], 10.0, 1e-12);
  EXPECT_EQ(acc.RmsStepDeg()[1], 0.0);
  EXPECT_EQ(acc.TotalVariationDegps(0.5)[2], 0.0);
}

TEST(RmsError, ByHand) {
  RmsErrorAccumulator acc;
  acc.Add(Eigen::Vector3d(1.0, 0.0, 2.0), Eigen::Vector3d(0.0, 0.0, 2.0));
  acc.Add(Eigen::Vector3d(0.0, 3.0, 2.0), Eigen::Vector3d(1.0, -1.0, 2.0));
  EXPECT_NEAR(acc.Rms()[0], 1.0, 1e-15);             // errors 1, -1
  EXPECT_NEAR(acc.Rms()[1], std::sqrt(8.0), 1e-15);  // errors 0, 4
  EXPECT_EQ(acc.Rms()[2], 0.0);
  EXPECT_EQ(acc.samples(), 2);
}

TEST(Bootstrap, MedianIntervalMatchesTheAsymptoticStandardError) {
  // The sample's quantiles of U(0, 1), (i + 1/2)/n: the median's standard error is
  // 1 / (2 f(m) sqrt(n)) = 1/(2 sqrt(400)) = 0.025 (f = 1), so a 95 % interval is about
  // 0.5 +- 1.96 (0.025) = [0.451, 0.549]; the bootstrap's own spread is a few per cent of that.
  std::vector<double> v;
  const int n = 400;
  for (int i = 0; i < n; ++i) v.push_back((i + 0.5) / n);
  const Interval ci = BootstrapMedianCi(v, 0.95, 4000, 42);
  EXPECT_NEAR(ci.low, 0.451, 0.008);
  EXPECT_NEAR(ci.high, 0.549, 0.008);
  // Seeded: the same seed gives the same interval, another seed a slightly different one.
  const Interval again = BootstrapMedianCi(v, 0.95, 4000, 42);
  EXPECT_EQ(ci.low, again.low);
  EXPECT_EQ(ci.high, again.high);
  const Interval other = BootstrapMedianCi(v, 0.95, 4000, 43);
  EXPECT_TRUE(other.low != ci.low || other.high != ci.high);
  // A constant sample has no spread.
  const Interval flat = BootstrapMedianCi(std::vector<double>(50, 3.0), 0.95, 100, 1);
  EXPECT_EQ(flat.low, 3.0);
  EXPECT_EQ(flat.high, 3.0);
  EXPECT_TRUE(std::isnan(BootstrapMedianCi({}, 0.95, 100, 1).low));
}

TEST(Improvement, MatchesPaperArithmetic) {
  // The paper: 0.77 -> 0.45 deg is a 41.56 % improvement.
  const auto pct = ImprovementPct({0.45, 0.31, 0.26}, {0.77, 0.59, 0.51});
  EXPECT_NEAR(pct[0], 41.56, 0.01);
  EXPECT_NEAR(pct[1], 47.46, 0.01);
  EXPECT_NEAR(pct[2], 49.02, 0.01);
}

TEST(Distribution, PercentilesOfKnownSample) {
  // 1..101: median 51, p95 at rank 0.95*100 = 95 -> 96, worst 101, mean 51.
  std::vector<double> v;
  for (int i = 101; i >= 1; --i) v.push_back(i);
  const Distribution d = Describe(v);
  EXPECT_DOUBLE_EQ(d.median, 51.0);
  EXPECT_DOUBLE_EQ(d.p95, 96.0);
  EXPECT_DOUBLE_EQ(d.worst, 101.0);
  EXPECT_DOUBLE_EQ(d.mean, 51.0);
  EXPECT_DOUBLE_EQ(Percentile({1.0, 2.0}, 0.5), 1.5);
}

}  // namespace run_metrics_test
}  // namespace hgv::bench
