// The fixed-time robust exact differentiator used for dz2/dt: accuracy on a smooth signal at the
// control periods, and a convergence time that does not grow with the initial derivative error.
#include "hgv/controller/fixed_time_differentiator.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "hgv/controller/gains.h"

namespace hgv::control {
namespace fixed_time_differentiator_test {

Eigen::Vector3d F(double t) {
  return {std::sin(2 * t), 0.5 * t * t, std::cos(t) - 0.3 * t};
}
Eigen::Vector3d DF(double t) {
  return {2 * std::cos(2 * t), t, -std::sin(t) - 0.3};
}

// Last time (within t_end) at which the derivative error exceeded tol, from w1(0) = f'(0) + e0.
double ConvergenceTime(double dt, double e0, double tol, double t_end, double* final_err) {
  FixedTimeDifferentiator d{DifferentiatorGains{}};
  d.Initialize(F(0.0), DF(0.0) + Eigen::Vector3d(e0, -e0, 0.5 * e0));
  double t_conv = 0.0;
  const long n = std::lround(t_end / dt);
  for (long k = 1; k <= n; ++k) {
    const double t = k * dt;
    const double err = (d.Update(F(t), dt) - DF(t)).cwiseAbs().maxCoeff();
    if (err > tol) t_conv = t;
    *final_err = err;
  }
  return t_conv;
}

class DifferentiatorPeriod : public ::testing::TestWithParam<double> {};

TEST_P(DifferentiatorPeriod, TracksTheDerivativeOfASmoothSignal) {
  const double dt = GetParam();
  // Two error sources: linear interpolation between samples lags the derivative by about half a
  // period (|f''| <= 4 here: 2 dt), and the sign terms chatter by about k2 h / 2 per substep h.
  const DifferentiatorGains g;
  const double tol = 2.0 * (2.0 * dt) + 2.0 * g.k2 * g.max_substep_s;
  double final_err = 0.0;
  const double t_conv = ConvergenceTime(dt, 0.0, tol, 5.0, &final_err);
  std::printf("dt = %g: |w1 - f'| < %.4f after %.3f s, final %.2e\n", dt, tol, t_conv, final_err);
  EXPECT_LT(t_conv, 0.5);
}

INSTANTIATE_TEST_SUITE_P(ControlPeriods, DifferentiatorPeriod, ::testing::Values(1e-3, 2e-3, 5e-3),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::to_string(std::lround(info.param * 1e3)) + "ms";
                         });

TEST(FixedTimeDifferentiator, ConvergenceTimeIsUniformInTheInitialError) {
  const DifferentiatorGains g;
  const double dt = 1e-3, tol = 4.0 * dt + 2.0 * g.k2 * g.max_substep_s;
  const double e0s[] = {1.0, 1e2, 1e4};
  double t[3];
  for (int i = 0; i < 3; ++i) {
    double final_err = 0.0;
    t[i] = ConvergenceTime(dt, e0s[i], tol, 5.0, &final_err);
    std::printf("initial derivative error %g: converged after %.3f s (final %.2e)\n", e0s[i], t[i],
                final_err);
    EXPECT_LT(final_err, tol);
  }
  // Four orders of magnitude more initial error, bounded extra time (a linear differentiator would
  // add the same time for every decade).
  EXPECT_LT(t[2], 1.0);
  EXPECT_LT(t[2] - t[1], 0.3);
}

TEST(FixedTimeDifferentiator, FirstUpdateInitialises) {
  FixedTimeDifferentiator d{DifferentiatorGains{}};
  EXPECT_FALSE(d.initialized());
  EXPECT_EQ(d.Update(Eigen::Vector3d(1, 2, 3), 1e-3), Eigen::Vector3d::Zero());
  EXPECT_EQ(d.value(), Eigen::Vector3d(1, 2, 3));
  // A ramp of slope 2 is differentiated up to the chattering of the discretised sign terms,
  // k2 h / 2 per substep h.
  const DifferentiatorGains g;
  double worst = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    d.Update(Eigen::Vector3d(1 + 2e-3 * k, 2, 3), 1e-3);
    if (k > 1000) worst = std::fmax(worst, std::abs(d.derivative()[0] - 2.0));
  }
  std::printf("ramp: worst derivative error %.2e (k2 h = %.2e)\n", worst, g.k2 * g.max_substep_s);
  EXPECT_LT(worst, g.k2 * g.max_substep_s);
  EXPECT_LT(std::abs(d.derivative()[1]), 1e-12);
}

}  // namespace fixed_time_differentiator_test
}  // namespace hgv::control
