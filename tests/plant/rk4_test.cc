// RK4 order of accuracy against closed-form solutions: halving h must cut the error by ~2^4.
#include "hgv/plant/rk4.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

namespace hgv::plant {
namespace rk4_test {

template <typename Vector, typename F>
Vector Integrate(const F& f, Vector x, double t_end, int steps) {
  const double h = t_end / steps;
  for (int i = 0; i < steps; ++i) x = Rk4Step(f, i * h, x, h);
  return x;
}

TEST(Rk4Step, FourthOrderOnExponentialDecay) {
  const auto f = [](double, const Eigen::Matrix<double, 1, 1>& x) {
    return Eigen::Matrix<double, 1, 1>(-x);
  };
  const Eigen::Matrix<double, 1, 1> x0(1.0);
  const double exact = std::exp(-2.0);
  double err[3];
  for (int k = 0; k < 3; ++k) err[k] = std::abs(Integrate(f, x0, 2.0, 10 << k)[0] - exact);
  for (int k = 0; k < 2; ++k) {
    const double order = std::log2(err[k] / err[k + 1]);
    EXPECT_GE(order, 3.8) << "k=" << k;
    EXPECT_LE(order, 4.2) << "k=" << k;
  }
}

// Harmonic oscillator x'' = -w^2 x, time-dependent forcing included so that the t argument of the
// stages is exercised: x'' = -w^2 x + cos(t), exact solution below for w = 2.
TEST(Rk4Step, FourthOrderOnForcedHarmonicOscillator) {
  const double w = 2.0;
  const auto f = [w](double t, const Eigen::Vector2d& x) {
    return Eigen::Vector2d(x[1], -w * w * x[0] + std::cos(t));
  };
  // x(0) = 1, x'(0) = 0: x = (1 - 1/3) cos(2t) + cos(t)/3.
  const auto exact = [](double t) { return (2.0 / 3.0) * std::cos(2.0 * t) + std::cos(t) / 3.0; };
  const double t_end = 5.0;
  double err[3];
  for (int k = 0; k < 3; ++k) {
    err[k] = std::abs(Integrate(f, Eigen::Vector2d(1.0, 0.0), t_end, 100 << k)[0] - exact(t_end));
  }
  for (int k = 0; k < 2; ++k) {
    const double order = std::log2(err[k] / err[k + 1]);
    EXPECT_GE(order, 3.8) << "k=" << k;
    EXPECT_LE(order, 4.2) << "k=" << k;
  }
}

}  // namespace rk4_test
}  // namespace hgv::plant
