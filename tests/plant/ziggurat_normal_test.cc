// The ziggurat against the normal distribution itself: its layer construction against the
// equal-area equations, and its samples against Phi (Kolmogorov-Smirnov), the tail probabilities
// of the standard tables, and the moments of N(0, 1).
#include "hgv/plant/ziggurat_normal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hgv::plant {
namespace ziggurat_normal_test {

double Density(double x) { return std::exp(-0.5 * x * x); }
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(ZigguratNormal, EveryLayerHasTheAreaOfTheBaseAndTheTopCloses) {
  const ZigguratNormal z;
  const auto& x = z.edges();
  const double v = ZigguratNormal::kV, r = ZigguratNormal::kR;
  // The base: rectangle [0, r] x [0, f(r)] plus the tail beyond r, integral sqrt(pi/2) erfc(r/sqrt2).
  EXPECT_NEAR(r * Density(r) + std::sqrt(M_PI / 2.0) * std::erfc(r / std::sqrt(2.0)), v, 1e-11);
  EXPECT_NEAR(x[0] * Density(r), v, 1e-15);
  for (int i = 1; i < ZigguratNormal::kLayers; ++i) {
    ASSERT_GT(x[i], x[i + 1]) << "edges must fall, layer " << i;
    const double top = i + 1 < ZigguratNormal::kLayers ? Density(x[i + 1]) : 1.0;
    // The top layer is closed by f(0) = 1: Marsaglia and Tsang chose r so that it is.
    EXPECT_NEAR(x[i] * (top - Density(x[i])), v, i + 1 < ZigguratNormal::kLayers ? 1e-15 : 1e-9)
        << "layer " << i;
  }
}

TEST(ZigguratNormal, SamplesFollowPhiByKolmogorovSmirnov) {
  const ZigguratNormal z;
  std::mt19937_64 rng(20261217);
  constexpr int kN = 200000;
  std::vector<double> s(kN);
  for (double& v : s) v = z(rng);
  std::sort(s.begin(), s.end());
  double d = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double f = Phi(s[i]);
    d = std::max({d, f - static_cast<double>(i) / kN, static_cast<double>(i + 1) / kN - f});
  }
  // The KS critical value at significance 0.001 is 1.949 / sqrt(n).
  EXPECT_LT(d, 1.949 / std::sqrt(static_cast<double>(kN)));
}

TEST(ZigguratNormal, TailAndWedgeProbabilitiesMatchTheTables) {
  const ZigguratNormal z;
  std::mt19937_64 rng(7);
  constexpr double kN = 4e6;
  double beyond_r = 0, above_3 = 0, below_minus_1 = 0, in_top_layer = 0;
  const double top_edge = z.edges()[ZigguratNormal::kLayers - 1];
  for (int i = 0; i < kN; ++i) {
    const double v = z(rng);
    beyond_r += std::fabs(v) > ZigguratNormal::kR;  // only the tail path makes these
    above_3 += v > 3.0;
    below_minus_1 += v < -1.0;
    in_top_layer += std::fabs(v) < top_edge;  // only the top layer's wedge makes these
  }
  const auto expect_count = [&](double count, double p, const char* what) {
    const double mean = kN * p, sd = std::sqrt(kN * p * (1.0 - p));
    EXPECT_NEAR(count, mean, 5.0 * sd) << what;
  };
  expect_count(beyond_r, std::erfc(ZigguratNormal::kR / std::sqrt(2.0)), "|z| > r");
  expect_count(above_3, 1.0 - Phi(3.0), "z > 3");          // 1.3499e-3 in the tables
  expect_count(below_minus_1, Phi(-1.0), "z < -1");        // 0.15866
  expect_count(in_top_layer, Phi(top_edge) - Phi(-top_edge), "|z| < x_255");
}

// Beyond r only the tail method draws: its conditional mean is the inverse Mills ratio
// phi(r) / (1 - Phi(r)) = 3.90, on each side.
TEST(ZigguratNormal, TheTailBeyondRHasTheNormalsConditionalMean) {
  const ZigguratNormal z;
  std::mt19937_64 rng(3);
  const double r = ZigguratNormal::kR;
  double sum[2] = {0, 0}, sum2[2] = {0, 0}, n[2] = {0, 0};
  for (int i = 0; i < 30000000; ++i) {
    const double v = z(rng);
    if (std::fabs(v) <= r) continue;
    const int side = v > 0;
    sum[side] += std::fabs(v), sum2[side] += v * v, n[side] += 1;
  }
  const double mills = Density(r) / std::sqrt(2.0 * M_PI) / (1.0 - Phi(r));
  for (int side = 0; side < 2; ++side) {
    ASSERT_GT(n[side], 1000) << "side " << side;
    const double mean = sum[side] / n[side];
    const double sd = std::sqrt(sum2[side] / n[side] - mean * mean);
    EXPECT_NEAR(mean, mills, 4.0 * sd / std::sqrt(n[side])) << (side ? "z > r" : "z < -r");
  }
}

TEST(ZigguratNormal, MomentsAreThoseOfTheStandardNormal) {
  const ZigguratNormal z;
  std::mt19937_64 rng(11);
  constexpr double kN = 1e6;
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  for (int i = 0; i < kN; ++i) {
    const double v = z(rng), v2 = v * v;
    m1 += v, m2 += v2, m3 += v2 * v, m4 += v2 * v2;
  }
  m1 /= kN, m2 /= kN, m3 /= kN, m4 /= kN;
  // Standard errors of the sample moments of N(0, 1): 1, sqrt(2), sqrt(15), sqrt(96) over sqrt(n).
  const double se = 1.0 / std::sqrt(kN);
  EXPECT_NEAR(m1, 0.0, 5 * se);
  EXPECT_NEAR(m2, 1.0, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(m3, 0.0, 5 * std::sqrt(15.0) * se);
  EXPECT_NEAR(m4, 3.0, 5 * std::sqrt(96.0) * se);
}

TEST(ZigguratNormal, TheSequenceDependsOnlyOnTheSeed) {
  const ZigguratNormal a, b;
  std::mt19937_64 r1(42), r2(42), r3(43);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a(r1);
    ASSERT_EQ(x, b(r2)) << "draw " << i;
    differ += x != a(r3);
  }
  EXPECT_GT(differ, 990);
}

}  // namespace ziggurat_normal_test
}  // namespace hgv::plant
