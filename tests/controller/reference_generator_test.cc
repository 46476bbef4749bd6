// The reference filter against the analytic response of a critically damped second-order system,
// x = c (1 - (1 + wn t) e^(-wn t)), and its derivatives, at the 1, 2 and 5 ms control periods.
#include "hgv/controller/reference_generator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include "hgv/units.h"

namespace hgv::control {
namespace reference_generator_test {

struct Analytic {
  double x, v, a;
};

// Step of height h at t0 from rest at c0 (time not aligned with any control period).
Analytic StepResponse(double c0, double h, double t0, double wn, double t) {
  if (t < t0) return {c0, 0.0, 0.0};
  const double tau = t - t0, decay = std::exp(-wn * tau);
  return {c0 + h * (1.0 - (1.0 + wn * tau) * decay), h * wn * wn * tau * decay,
          h * wn * wn * (1.0 - wn * tau) * decay};
}

class ReferenceStep : public ::testing::TestWithParam<double> {};

TEST_P(ReferenceStep, MatchesTheAnalyticStepResponse) {
  const double dt = GetParam();
  ReferenceProfile p;
  p.omega_n_radps = 2.0;
  p.channel[0] = {{0.0, 0.0}, {0.7337, -0.2}};  // mu
  p.channel[1] = {{0.0, 0.1}, {0.5013, 0.3}};   // alpha
  // beta: empty schedule, held at zero.
  ReferenceGenerator gen(p);
  EXPECT_DOUBLE_EQ(gen.current().x1d[1], 0.1);
  double max_err[3] = {0, 0, 0};
  const long n = std::lround(4.0 / dt);
  for (long k = 0; k < n; ++k) {
    const Reference& r = gen.Step(k * dt, dt);
    const double t = (k + 1) * dt;
    const Analytic mu = StepResponse(0.0, -0.2, 0.7337, 2.0, t);
    const Analytic al = StepResponse(0.1, 0.2, 0.5013, 2.0, t);
    max_err[0] =
        std::fmax(max_err[0], std::fmax(std::abs(r.x1d[0] - mu.x), std::abs(r.x1d[1] - al.x)));
    max_err[1] = std::fmax(max_err[1],
                           std::fmax(std::abs(r.x1d_dot[0] - mu.v), std::abs(r.x1d_dot[1] - al.v)));
    max_err[2] = std::fmax(
        max_err[2], std::fmax(std::abs(r.x1d_ddot[0] - mu.a), std::abs(r.x1d_ddot[1] - al.a)));
    ASSERT_EQ(r.x1d[2], 0.0);
    ASSERT_EQ(r.x1d_ddot[2], 0.0);
  }
  // Exact discretisation: only rounding remains, whatever the step.
  EXPECT_LT(max_err[0], 1e-13) << "dt = " << dt;
  EXPECT_LT(max_err[1], 1e-13) << "dt = " << dt;
  EXPECT_LT(max_err[2], 1e-12) << "dt = " << dt;
}

INSTANTIATE_TEST_SUITE_P(ControlPeriods, ReferenceStep, ::testing::Values(1e-3, 2e-3, 5e-3),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::to_string(std::lround(info.param * 1e3)) + "ms";
                         });

TEST(ReferenceGenerator, SeveralSwitchesInsideOneStepAreExact) {
  ReferenceProfile p;
  p.channel[1] = {{0.0, 0.0}, {0.1, 1.0}, {0.3, -1.0}, {0.35, 0.5}};
  ReferenceGenerator coarse(p), fine(p);
  coarse.Step(0.0, 0.5);
  for (int k = 0; k < 500; ++k) fine.Step(k * 1e-3, 1e-3);
  EXPECT_NEAR(coarse.current().x1d[1], fine.current().x1d[1], 1e-12);
  EXPECT_NEAR(coarse.current().x1d_dot[1], fine.current().x1d_dot[1], 1e-12);
  EXPECT_NEAR(coarse.current().x1d_ddot[1], fine.current().x1d_ddot[1], 1e-11);
}

TEST(ReferenceGenerator, PaperProfile) {
  const ReferenceProfile p = PaperReferenceProfile();
  EXPECT_DOUBLE_EQ(p.omega_n_radps, 2.0);
  ReferenceGenerator gen(p);
  EXPECT_NEAR(gen.current().x1d[0], 0.0, 1e-15);
  EXPECT_NEAR(gen.current().x1d[1], 2 * kDegToRad, 1e-15);
  EXPECT_NEAR(gen.current().x1d[2], 0.0, 1e-15);
  // NOTES.md schedule, as a superposition of analytic step responses (degrees).
  auto mu = [](double t) {
    return StepResponse(0, 10, 2, 2, t).x + StepResponse(0, -20, 10, 2, t).x +
           StepResponse(0, 10, 16, 2, t).x;
  };
  auto alpha = [](double t) {
    return StepResponse(2, 4, 1, 2, t).x + StepResponse(0, -2, 12, 2, t).x;
  };
  const double dt = 1e-3;
  double worst = 0.0;
  for (long k = 0; k < 20000; ++k) {
    const Reference& r = gen.Step(k * dt, dt);
    const double t = (k + 1) * dt;
    worst = std::fmax(worst, std::fmax(std::abs(r.x1d[0] / kDegToRad - mu(t)),
                                       std::abs(r.x1d[1] / kDegToRad - alpha(t))));
    ASSERT_EQ(r.x1d[2], 0.0);
  }
  EXPECT_LT(worst, 1e-10);
  // Spot values by hand: one second after a step of h from rest, x = h (1 - 3 e^-2) = 0.594 h.
  EXPECT_NEAR(alpha(2.0), 2 + 4 * 0.5939942, 1e-6);
  EXPECT_NEAR(mu(3.0), 10 * 0.5939942, 1e-6);
  EXPECT_NEAR(gen.current().x1d[0] / kDegToRad, 0.0, 0.1);  // 4 s after the last step to 0
  gen.Reset();
  EXPECT_NEAR(gen.current().x1d[1], 2 * kDegToRad, 1e-15);
  EXPECT_EQ(gen.current().x1d_dot[1], 0.0);
}

TEST(ReferenceGenerator, RejectsBadProfiles) {
  ReferenceProfile p;
  p.omega_n_radps = 0.0;
  EXPECT_THROW(ReferenceGenerator{p}, std::invalid_argument);
  ReferenceProfile q;
  q.channel[1] = {{1.0, 0.0}, {0.5, 0.1}};
  try {
    ReferenceGenerator gen(q);
    ADD_FAILURE() << "decreasing times accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("alpha step 1"), std::string::npos) << e.what();
  }
}

}  // namespace reference_generator_test
}  // namespace hgv::control
