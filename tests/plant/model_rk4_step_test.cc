// HgvModel::Rk4Step (later stages' trigonometry by angle addition) against the generic Rk4Step
// on HgvModel::Derivatives (libm at every stage): the same step to round-off, over one step and
// over a trajectory, and the same refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "hgv/plant/hgv_model.h"
#include "hgv/plant/rk4.h"
#include "hgv/units.h"

namespace hgv::plant {
namespace {

StateVector Glide() {
  StateVector x;
  x << 0.0, 0.0, 30000.0, 3000.0, 0.0, 0.0, 0.0, 2.0 * kDegToRad, 0.0, 0.0, 0.0, 0.0;
  return x;
}

StateVector GenericStep(const HgvModel& m, const StateVector& x, const Eigen::Vector3d& u,
                        double h) {
  const auto f = [&](double, const StateVector& s) { return m.Derivatives(s, u); };
  return Rk4Step(f, 0.0, x, h);
}

// |a - b| per entry, over the entry's own scale (its size, or what one step moves it).
double WorstScaledDifference(const StateVector& a, const StateVector& b, const StateVector& x0) {
  double worst = 0.0;
  for (int i = 0; i < kStateSize; ++i) {
    const double scale = std::max({std::abs(x0[i]), std::abs(b[i] - x0[i]), 1e-6});
    worst = std::max(worst, std::abs(a[i] - b[i]) / scale);
  }
  return worst;
}

TEST(HgvModelRk4Step, EqualsTheGenericStepToRoundOffAtRandomStates) {
  const HgvModel model(VehicleParams{}, ModelUncertainty{});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    StateVector x = Glide();
    x[kGamma] = 0.1 * unit(rng);
    x[kChi] = 3.0 * unit(rng);
    x[kMu] = 0.5 * unit(rng);
    x[kAlpha] = 0.15 * unit(rng);
    x[kBeta] = 0.05 * unit(rng);
    for (int i = kP; i <= kR; ++i) x[i] = 0.5 * unit(rng);
    const Eigen::Vector3d u(0.1 * unit(rng), 0.2 * unit(rng), 0.1 * unit(rng));
    // 1 ms as the bench steps, and 20 ms: some stage increments beyond the series (libm there).
    for (double h : {1e-3, 2e-2}) {
      const StateVector generic = GenericStep(model, x, u, h);
      const StateVector own = model.Rk4Step(x, u, h);
      worst = std::max(worst, WorstScaledDifference(own, generic, x));
    }
  }
  std::printf("worst scaled difference over 1000 steps: %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(HgvModelRk4Step, FollowsTheGenericTrajectoryOverTwoSeconds) {
  const HgvModel model(VehicleParams{}, ModelUncertainty{});
  const Eigen::Vector3d u(0.0, -0.02, 0.0);
  StateVector a = Glide(), b = Glide();
  a[kP] = b[kP] = 0.05;  // roll, so that every angle moves
  for (int k = 0; k < 2000; ++k) {
    a = model.Rk4Step(a, u, 1e-3);
    b = GenericStep(model, b, u, 1e-3);
  }
  EXPECT_GT(std::abs(a[kMu]), 1e-3);  // mu moved
  EXPECT_LT(WorstScaledDifference(a, b, Glide()), 1e-10);
}

TEST(HgvModelRk4Step, RefusesWhatDerivativesRefuses) {
  const HgvModel model(VehicleParams{}, ModelUncertainty{});
  StateVector x = Glide();
  x[kBeta] = 0.5 * kPi;
  EXPECT_THROW(model.Rk4Step(x, Eigen::Vector3d::Zero(), 1e-3), std::domain_error);
  x = Glide();
  x[kQ] = std::nan("");
  EXPECT_THROW(model.Rk4Step(x, Eigen::Vector3d::Zero(), 1e-3), std::domain_error);
  // A state the first stage accepts whose derivative overflows (p r of the pitch equation): the
  // second stage's state is not finite and is refused like any other.
  x = Glide();
  x[kP] = x[kQ] = x[kR] = 1e200;
  EXPECT_NO_THROW(model.Derivatives(x, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(model.Derivatives(x, Eigen::Vector3d::Zero()).allFinite());
  EXPECT_THROW(model.Rk4Step(x, Eigen::Vector3d::Zero(), 1e-3), std::domain_error);
}

}  // namespace
}  // namespace hgv::plant
