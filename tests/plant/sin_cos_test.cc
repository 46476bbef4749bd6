// The angle-addition sines and cosines of RK4's later stages against libm: within a few ulps
// over the series' range, libm itself beyond it and for non-finite increments.
#include "hgv/plant/sin_cos.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hgv::plant {
namespace {

TEST(ShiftedSinCos, EqualsLibmWithinFourUlpsOverTheSeriesRange) {
  const double eps = std::numeric_limits<double>::epsilon();
  double worst_ulps = 0.0;
  for (double a = -3.3; a <= 3.3; a += 0.0137) {
    const SinCos at_a = SinCosOf(a);
    for (double d : {0.0, 1e-12, -3e-9, 2.5e-6, -7e-5, 1.3e-4, -9.9e-4, 4e-3, -8.5e-3, 1e-2}) {
      const double shifted = a + d;
      const double exact_d = shifted - a;  // the increment the caller passes: exact (Sterbenz)
      const SinCos s = ShiftedSinCos(at_a, exact_d, shifted);
      // libm is within an ulp of the true value; the sum of the two terms within two more.
      EXPECT_NEAR(s.sin, std::sin(shifted), 4.0 * eps) << "a " << a << " d " << d;
      EXPECT_NEAR(s.cos, std::cos(shifted), 4.0 * eps) << "a " << a << " d " << d;
      worst_ulps = std::max({worst_ulps, std::abs(s.sin - std::sin(shifted)) / eps,
                             std::abs(s.cos - std::cos(shifted)) / eps});
    }
  }
  std::printf("worst difference from libm: %.2f eps\n", worst_ulps);
}

TEST(ShiftedSinCos, IsSinAndCosOfTheShiftedAngleNotOfTheBase) {
  // Independent values: sin(pi/6 + 0.01) and cos(pi/6 + 0.01) by the addition theorem in long
  // double from libm's long double sin/cos of the two parts.
  const long double a = 0.52359877559829887308L, d = 0.01L;
  const long double sin_ref = std::sin(a) * std::cos(d) + std::cos(a) * std::sin(d);
  const long double cos_ref = std::cos(a) * std::cos(d) - std::sin(a) * std::sin(d);
  const double base = static_cast<double>(a), shifted = base + 0.01;
  const SinCos s = ShiftedSinCos(SinCosOf(base), shifted - base, shifted);
  EXPECT_NEAR(s.sin, static_cast<double>(sin_ref), 1e-15);
  EXPECT_NEAR(s.cos, static_cast<double>(cos_ref), 1e-15);
  EXPECT_GT(std::abs(s.sin - std::sin(base)), 8e-3);  // it moved
}

TEST(ShiftedSinCos, CallsLibmBeyondTheSeriesRangeAndForNonFiniteIncrements) {
  const SinCos at_a = SinCosOf(0.4);
  const SinCos far = ShiftedSinCos(at_a, 0.5, 0.9);
  EXPECT_EQ(far.sin, std::sin(0.9));
  EXPECT_EQ(far.cos, std::cos(0.9));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SinCos bad = ShiftedSinCos(at_a, nan, nan);
  EXPECT_TRUE(std::isnan(bad.sin));
  EXPECT_TRUE(std::isnan(bad.cos));
}

}  // namespace
}  // namespace hgv::plant
