// Fixed-time convergence of the observers (21) and (22), driven alone with a known Delta(t) whose
// derivative is bounded below L, from initial output errors over five orders of magnitude.
#include "hgv/controller/fixed_time_observer.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "hgv/controller/gains.h"

namespace hgv::control {
namespace fixed_time_observer_test {

// s' = known(t) + Delta(t), with s(t) in closed form so that the observer sees the exact signal.
struct Scenario {
  Eigen::Vector3d (*known)(double t);
  Eigen::Vector3d (*delta)(double t);
  Eigen::Vector3d (*s)(double t);
};

// Observer (21): y1' = y2 + Delta_1. ||dDelta_1/dt|| <= sqrt(0.6^2 + 0.3^2 + 0.25^2) = 0.716 < L1.
Eigen::Vector3d Y2(double t) {
  return {0.5 * std::cos(3 * t), -0.4 * std::sin(2 * t), 0.1};
}
Eigen::Vector3d Delta1(double t) {
  return {0.3 * std::sin(2 * t), 0.2 * std::cos(1.5 * t), 0.25 * std::sin(t + 0.5)};
}
Eigen::Vector3d Y1(double t) {
  return {0.5 / 3 * std::sin(3 * t) + 0.15 * (1 - std::cos(2 * t)),
          0.2 * (std::cos(2 * t) - 1) + 0.2 / 1.5 * std::sin(1.5 * t),
          0.1 * t + 0.25 * (std::cos(0.5) - std::cos(t + 0.5))};
}

// Observer (22): y2' = (a + b u)(t) + Delta_3. ||dDelta_3/dt|| <= sqrt(0.68^2 + 0.4^2 + 0.2^2)
// = 0.814 < L2 = 0.9.
Eigen::Vector3d KnownRate(double t) {
  return {std::sin(t), 0.3, -std::cos(2 * t)};
}
Eigen::Vector3d Delta3(double t) {
  return {0.5 + 0.4 * std::sin(1.7 * t), -0.8 + 0.5 * std::cos(0.8 * t), 0.1 * std::sin(2 * t)};
}
Eigen::Vector3d Y2Signal(double t) {
  return {(1 - std::cos(t)) + 0.5 * t + 0.4 / 1.7 * (1 - std::cos(1.7 * t)),
          0.3 * t - 0.8 * t + 0.5 / 0.8 * std::sin(0.8 * t),
          -0.5 * std::sin(2 * t) + 0.05 * (1 - std::cos(2 * t))};
}

struct Result {
  double converged_at_s;  // after this time both errors stay below their thresholds
  double final_delta_error;
};

// Runs the observer from s_hat(0) = s(0) + e0 d, Delta_hat(0) = 0 with explicit Euler at dt_s.
Result Simulate(const ObserverPairGains& gains, const Scenario& sc, double e0, double dt_s,
                double t_end_s, double delta_tol, double e_tol) {
  const Eigen::Vector3d d = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  FixedTimeObserver obs(gains);
  obs.SetState(sc.s(0.0) + e0 * d, Eigen::Vector3d::Zero());
  Result r{0.0, 0.0};
  const long n = std::lround(t_end_s / dt_s);
  for (long k = 0; k <= n; ++k) {
    const double t = k * dt_s;
    const double delta_err = (obs.delta_hat() - sc.delta(t)).norm();
    const double e = (obs.s_hat() - sc.s(t)).norm();
    if (delta_err > delta_tol || e > e_tol) r.converged_at_s = t + dt_s;
    r.final_delta_error = delta_err;
    obs.Step(sc.s(t), sc.known(t), dt_s);
  }
  return r;
}

void CheckFixedTime(const ObserverPairGains& gains, double L, const Scenario& sc,
                    const char* name) {
  const double t_o = FixedTimeBound(gains.la, gains.lb, gains.lc, L, gains.p);
  const double dt = 1e-4, delta_tol = 5e-3, e_tol = 1e-5;
  const double t_end = t_o + 1.0;  // "stay there": one more second below the thresholds
  const double e0s[] = {1e-3, 1e-1, 1e1, 1e2, 1e3};
  double t_conv[5];
  for (int i = 0; i < 5; ++i) {
    const Result r = Simulate(gains, sc, e0s[i], dt, t_end, delta_tol, e_tol);
    t_conv[i] = r.converged_at_s;
    std::printf(
        "%s: ||e(0)|| = %g converged at %.4f s (t_o = %.4f s), final ||z - Delta|| = %.2e\n", name,
        e0s[i], t_conv[i], t_o, r.final_delta_error);
    EXPECT_LT(t_conv[i], t_o) << name << " from ||e(0)|| = " << e0s[i];
  }
  // Fixed time: 10x and 100x larger initial errors add almost nothing. The l_b e ||e||^(p-1) term
  // brings any ||e|| down to 1 within 1/(l_b (p - 1)) s, however large it starts.
  EXPECT_LT(t_conv[4] - t_conv[3], 0.5 / (gains.lb * (gains.p - 1.0))) << name;
  EXPECT_LT(t_conv[4] - t_conv[2], 1.0 / (gains.lb * (gains.p - 1.0))) << name;
}

TEST(FixedTimeObserver, Eq21ConvergesWithinTheFixedTimeBound) {
  const ObserverGains g;
  CheckFixedTime({g.l1, g.l2, g.l3, g.p}, g.L1, {&Y2, &Delta1, &Y1}, "observer (21)");
}

TEST(FixedTimeObserver, Eq22ConvergesWithinTheFixedTimeBound) {
  const ObserverGains g;
  CheckFixedTime({g.l4, g.l5, g.l6, g.p}, g.L2, {&KnownRate, &Delta3, &Y2Signal}, "observer (22)");
}

// Mean and maximum of ||Delta_hat - Delta|| over the last second of 10 s with a constant Delta, the
// observer advanced once per sampling period dt in `substeps` steps. Sampled once per period, a
// switching cycle locked to the period shows as a constant offset: the mean alone would hide it.
void SwitchingError(double dt, int substeps, double* mean_error, double* max_error) {
  const ObserverGains g;
  FixedTimeObserver obs({g.l1, g.l2, g.l3, g.p});
  const Eigen::Vector3d delta(0.002, -0.004, 0.001), known(0.001, 0.0, 0.0);
  Eigen::Vector3d s(0.01, 0.02, 0.0);
  obs.Initialize(s);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  *max_error = 0.0;
  const long n = std::lround(10.0 / dt), n_last = std::lround(1.0 / dt);
  for (long k = 0; k < n; ++k) {
    const Eigen::Vector3d s_next = s + dt * (known + delta);  // exact: s is linear in t
    obs.Advance(s, s_next, known, known, dt, substeps);
    s = s_next;
    if (k >= n - n_last) {
      mean += obs.delta_hat() / n_last;
      *max_error = std::fmax(*max_error, (obs.delta_hat() - delta).norm());
    }
  }
  *mean_error = (mean - delta).norm();
}

TEST(FixedTimeObserver, AdvanceWithOneSubstepIsOneEulerStep) {
  const ObserverGains g;
  FixedTimeObserver a({g.l1, g.l2, g.l3, g.p}), b({g.l1, g.l2, g.l3, g.p});
  a.SetState(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.01, 0.0, -0.01));
  b = a;
  const Eigen::Vector3d s0(0.0, 0.1, 0.2), s1(0.5, 0.5, 0.5), k0(1.0, 2.0, 3.0), k1(9, 9, 9);
  a.Advance(s0, s1, k0, k1, 1e-3, 1);
  b.Step(s0, k0, 1e-3);
  EXPECT_EQ(a.s_hat(), b.s_hat());
  EXPECT_EQ(a.delta_hat(), b.delta_hat());
}

TEST(FixedTimeObserver, SubstepsShrinkTheSwitchingOfTheEstimate) {
  // One Euler step per 5 ms period: Delta_hat moves by l3 dt = 0.025 per step, more than the
  // 0.0046 being estimated. 50 substeps of 0.1 ms on the interpolated samples bring the switching
  // down to l3 h = 5e-4.
  const double l3 = ObserverGains{}.l3;
  double mean1, max1, mean50, max50;
  SwitchingError(5e-3, 1, &mean1, &max1);
  SwitchingError(5e-3, 50, &mean50, &max50);
  std::printf("5 ms: one step: mean %.2e max %.2e; 50 substeps: mean %.2e max %.2e\n", mean1, max1,
              mean50, max50);
  EXPECT_LT(max1, 2.0 * l3 * 5e-3);
  EXPECT_LT(max50, 3.0 * l3 * 1e-4);
  EXPECT_LT(max50, 0.1 * max1);
}

}  // namespace fixed_time_observer_test
}  // namespace hgv::control
