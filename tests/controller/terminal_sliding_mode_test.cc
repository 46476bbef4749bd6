// The law (29)-(30) on the nominal double integrator y1' = y2, y2' = u (a = 0, b = I, no observer):
// finite-time convergence on the manifold, told apart from exponential decay by how the time per
// decade of ||y1|| shrinks.
#include "hgv/controller/terminal_sliding_mode.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "hgv/controller/vector_ops.h"

namespace hgv::control {
namespace terminal_sliding_mode_test {

struct Trace {
  std::vector<double> decade_time_s;  // first time ||y1|| < 10^-k, k = 1, 2, ...
  double final_norm;
  double final_S;
};

// u = -v held over each step; the double integrator is integrated exactly for constant u.
Trace Simulate(const ControllerGains& g, double dt_s, double t_end_s, int decades) {
  TerminalSlidingMode law(g);
  Eigen::Vector3d y1(0.1, -0.05, 0.08), y2(0.0, 0.02, 0.0);
  Trace tr;
  tr.decade_time_s.assign(decades, NAN);
  const long n = std::lround(t_end_s / dt_s);
  for (long k = 0; k <= n; ++k) {
    const double norm = y1.norm();
    for (int d = 0; d < decades; ++d)
      if (std::isnan(tr.decade_time_s[d]) && norm < std::pow(10.0, -(d + 1)))
        tr.decade_time_s[d] = k * dt_s;
    const TerminalSlidingMode::Terms terms = law.Evaluate(y1, y2);
    const Eigen::Vector3d u = -terms.v;
    tr.final_S = terms.S.norm();
    law.Advance(terms, dt_s);
    y1 += dt_s * y2 + 0.5 * dt_s * dt_s * u;
    y2 += dt_s * u;
  }
  tr.final_norm = y1.norm();
  return tr;
}

void Print(const char* name, const Trace& tr) {
  std::printf("%s: final ||y1|| = %.3e, ||S|| = %.3e; decade times:", name, tr.final_norm,
              tr.final_S);
  for (double t : tr.decade_time_s) std::printf(" %.3f", t);
  std::printf("\n");
}

double MeanInterval(const Trace& tr, int first_decade, int last_decade) {
  return (tr.decade_time_s[last_decade - 1] - tr.decade_time_s[first_decade - 1]) /
         (last_decade - first_decade);
}

ControllerGains LinearGains() {
  // All exponents 1: u = -(k1 y1 + k2 y2 + (eta1 + eta2) S), an exponentially stable linear law
  // with the same gains (not a valid gain set for ValidateGains, which TerminalSlidingMode does
  // not need).
  ControllerGains g;
  g.r2 = 1.0;
  g.r3 = 1.0;
  g.r1_rule = R1Rule::kHomogeneous;  // r1 = 1
  return g;
}

TEST(TerminalSlidingMode, HomogeneousExponentsConvergeInFiniteTime) {
  ControllerGains g;
  g.r1_rule = R1Rule::kHomogeneous;  // r1 = r2/(2 - r2) = 0.667
  const double dt = 1e-4;
  const Trace ftc = Simulate(g, dt, 12.0, 9);
  const Trace lin = Simulate(LinearGains(), dt, 12.0, 9);
  Print("finite-time law", ftc);
  Print("linear law", lin);
  // Down to 1e-9 (far below any noise floor) within a few seconds, and then it stays near zero.
  ASSERT_FALSE(std::isnan(ftc.decade_time_s[8]));
  EXPECT_LT(ftc.decade_time_s[8], 4.0);
  EXPECT_LT(ftc.final_norm, 1e-12);
  // Exponential decay spends the same time on every decade (the harness shows it: within 10 %)...
  const double lin_early = MeanInterval(lin, 2, 5), lin_late = MeanInterval(lin, 6, 9);
  EXPECT_NEAR(lin_late, lin_early, 0.1 * lin_early);
  // ...the finite-time law ever less: the time per decade shrinks, so their sum (the settling
  // time) is finite. Decades 6..9 go more than 3x faster than decades 2..5, and 10x faster than
  // the linear law's.
  const double ftc_early = MeanInterval(ftc, 2, 5), ftc_late = MeanInterval(ftc, 6, 9);
  std::printf("seconds per decade: finite-time %.3f -> %.3f, linear %.3f -> %.3f\n", ftc_early,
              ftc_late, lin_early, lin_late);
  EXPECT_LT(ftc_late, ftc_early / 3.0);
  EXPECT_LT(ftc_late, lin_late / 10.0);
  EXPECT_LT(ftc.decade_time_s[8], lin.decade_time_s[4]);  // 1e-9 before the linear law's 1e-5
}

TEST(TerminalSlidingMode, PaperExponentR1AboveOneDecaysOnlyAlgebraically) {
  // The paper's r1 = 2 r2/(2 - r2) = 1.333 > 1: on S = 0, y2 ~ |y1|^(r1/r2) = |y1|^(5/3), so
  // ||y1|| ~ t^(-3/2): the manifold is reached but y1 is not removed in finite time.
  ControllerGains g;
  g.r1_rule = R1Rule::kPaper;  // not a valid gain set (ValidateGains), which the law does not need
  ASSERT_NEAR(g.r1(), 4.0 / 3.0, 1e-15);
  const Trace paper = Simulate(g, 1e-4, 20.0, 3);
  Print("paper r1", paper);
  EXPECT_LT(paper.final_S, 1e-9);     // on the manifold
  EXPECT_GT(paper.final_norm, 1e-3);  // yet after 20 s ||y1|| is still above 1e-3
  EXPECT_LT(paper.final_norm, 0.05);  // and it is decaying
}

TEST(TerminalSlidingMode, ManifoldIsZeroAtTheStartWithoutVelocityError) {
  // S(0) = y~2(0) + 0: the integral starts at zero, so the law has no initial kick from it.
  const ControllerGains g;
  TerminalSlidingMode law(g);
  const Eigen::Vector3d y2(0.01, 0.0, -0.02);
  const TerminalSlidingMode::Terms t = law.Evaluate(Eigen::Vector3d(0.1, 0.2, 0.3), y2);
  EXPECT_EQ(t.S, y2);
  // v = reach + eta1 S + eta2 sig(S, r3), by hand for this S: ||S|| = 0.0223607,
  // ||S||^0.8 / ||S|| = 0.0223607^-0.2 = 2.138469.
  const Eigen::Vector3d expected_v = t.reach + 2.0 * y2 + 0.5 * 2.138469 * y2;
  EXPECT_NEAR((t.v - expected_v).norm(), 0.0, 1e-8);
  law.Advance(t, 0.01);
  EXPECT_NEAR((law.integral() - 0.01 * t.reach).norm(), 0.0, 1e-15);
}

}  // namespace terminal_sliding_mode_test
}  // namespace hgv::control
