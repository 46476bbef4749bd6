#pragma once
// sin and cos of an angle moved by a small increment d, from those of the angle, without libm:
//   sin(a + d) = sin a + (sin a (cos d - 1) + cos a sin d)
//   cos(a + d) = cos a + (cos a (cos d - 1) - sin a sin d)
// with sin d and cos d - 1 from their Taylor series. RK4's stages move the plant's angles by
// h/2 to h times their rates (about 1e-4 rad at 1 ms). Up to |d| = 1e-2 rad the series below are
// exact in double precision (the first term left out is below 1e-21 of the result), so a stage's
// five angles cost a few dozen multiplications instead of five libm sincos calls, which were a
// third of a plant step. Beyond that range (or for a non-finite d) libm is called.

#include <cmath>

namespace hgv::plant {

struct SinCos {
  double sin;
  double cos;
};

inline SinCos SinCosOf(double angle_rad) {
  return {std::sin(angle_rad), std::cos(angle_rad)};
}

// Largest |d| the series serve.
constexpr double kMaxSeriesShift_rad = 1e-2;

// sin and cos of shifted_rad = a + d, given `at_a` = sin and cos of a, and d = shifted_rad - a.
inline SinCos ShiftedSinCos(const SinCos& at_a, double d_rad, double shifted_rad) {
  if (!(std::abs(d_rad) <= kMaxSeriesShift_rad)) return SinCosOf(shifted_rad);
  const double d2 = d_rad * d_rad;
  // sin d = d - d^3/3! + d^5/5! - d^7/7!, error below d^9/9! < 3e-24 at |d| = 1e-2;
  // cos d - 1 = -d^2/2! + d^4/4! - d^6/6! + d^8/8!, error below d^10/10! < 3e-27.
  const double sin_d =
      d_rad * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))));
  const double cos_d_minus_1 =
      d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
  return {at_a.sin + (at_a.sin * cos_d_minus_1 + at_a.cos * sin_d),
          at_a.cos + (at_a.cos * cos_d_minus_1 - at_a.sin * sin_d)};
}

}  // namespace hgv::plant
