// ValidateGains (condition (23) and the ranges of (29)-(30)) and the fixed-time bound (28).
#include "hgv/controller/gains.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace hgv::control {
namespace gains_test {

// The message ValidateGains throws for g, or "" if it accepts g.
std::string Rejection(const ControllerGains& g, const std::string& where = "controller") {
  try {
    ValidateGains(g, where);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ValidateGains, DefaultsPass) {
  // NOTES.md's stable set: l1 = 8 > sqrt(10) = 3.16, l3 = 5 > 4 L1 = 4; l4 = 6 > sqrt(8) = 2.83,
  // l6 = 4 > 4 L2 = 3.6.
  const ControllerGains g;
  EXPECT_DOUBLE_EQ(g.observer.l1, 8.0);
  EXPECT_DOUBLE_EQ(g.observer.l6, 4.0);
  EXPECT_LT(4.0 * g.observer.L1, g.observer.l3);
  EXPECT_LT(4.0 * g.observer.L2, g.observer.l6);
  EXPECT_NO_THROW(ValidateGains(g));
  // The homogeneous rule by default (NOTES.md erratum 13): r1 = r2/(2 - r2) = 0.8/1.2 = 2/3.
  EXPECT_EQ(g.r1_rule, R1Rule::kHomogeneous);
  EXPECT_NEAR(g.r1(), 2.0 / 3.0, 1e-15);
}

TEST(ValidateGains, R1RulesByHand) {
  ControllerGains g;
  g.r2 = 0.5;  // homogeneous: 0.5/1.5 = 1/3; paper: 1/1.5 = 2/3
  EXPECT_NEAR(g.r1(), 1.0 / 3.0, 1e-15);
  g.r1_rule = R1Rule::kPaper;
  EXPECT_NEAR(g.r1(), 2.0 / 3.0, 1e-15);
  EXPECT_EQ(Rejection(g), "");
  g.r2 = 0.6;  // paper: 1.2/1.4 = 6/7, still inside (0, 1)
  EXPECT_NEAR(g.r1(), 6.0 / 7.0, 1e-15);
  EXPECT_EQ(Rejection(g), "");
}

TEST(ValidateGains, PaperRuleOutsideTheProofIsRejectedNamingTheRule) {
  ControllerGains g;
  g.r1_rule = R1Rule::kPaper;  // r2 = 0.8: r1 = 1.6/1.2 = 4/3 > 1
  const std::string msg = Rejection(g, "scenario.controller");
  EXPECT_NE(msg.find("scenario.controller.r1_rule = paper"), std::string::npos) << msg;
  EXPECT_NE(msg.find("r1 = 2 r2/(2 - r2) = 1.333333333"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0 < r1 < 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("r2 < 2/3"), std::string::npos) << msg;
  g.r2 = 0.7;  // just above 2/3: r1 = 1.4/1.3 = 1.077
  EXPECT_NE(Rejection(g).find("r1 = 2 r2/(2 - r2) = 1.076923"), std::string::npos) << Rejection(g);
  g.r1_rule = R1Rule::kHomogeneous;  // r1 = 0.7/1.3 = 0.538
  EXPECT_EQ(Rejection(g), "");
}

struct Violation {
  const char* name;
  std::function<void(ControllerGains&)> apply;
  const char* key;        // must appear in the message
  const char* condition;  // must appear in the message
};

TEST(ValidateGains, RejectsEachViolationNamingTheKey) {
  const Violation cases[] = {
      {"l1 <= sqrt(2 l3)", [](ControllerGains& g) { g.observer.l1 = 3.0; },
       "controller.observer.l1 = 3", "l1 > sqrt(2 l3) = 3.162"},
      {"l2 <= 0", [](ControllerGains& g) { g.observer.l2 = 0.0; }, "controller.observer.l2 = 0",
       "l2 > 0"},
      {"l3 <= 4 L1", [](ControllerGains& g) { g.observer.l3 = 3.9; },
       "controller.observer.l3 = 3.9", "l3 > 4 L1 = 4"},
      {"L1 raised above l3/4", [](ControllerGains& g) { g.observer.L1 = 1.3; },
       "controller.observer.l3 = 5", "l3 > 4 L1 = 5.2"},
      {"L1 < 0", [](ControllerGains& g) { g.observer.L1 = -1.0; }, "controller.observer.L1 = -1",
       "L1 >= 0"},
      {"l4 <= sqrt(2 l6)", [](ControllerGains& g) { g.observer.l4 = 2.8; },
       "controller.observer.l4 = 2.8", "l4 > sqrt(2 l6) = 2.828"},
      {"l5 <= 0", [](ControllerGains& g) { g.observer.l5 = -2.0; }, "controller.observer.l5 = -2",
       "l5 > 0"},
      {"l6 <= 4 L2", [](ControllerGains& g) { g.observer.l6 = 3.6; },
       "controller.observer.l6 = 3.6", "l6 > 4 L2 = 3.6"},
      {"observer substep < 0", [](ControllerGains& g) { g.observer.max_substep_s = -1e-4; },
       "controller.observer.max_substep_s = -0.0001", "max_substep_s >= 0"},
      {"p <= 1", [](ControllerGains& g) { g.observer.p = 1.0; }, "controller.observer.p = 1",
       "p > 1"},
      {"k1 <= 0", [](ControllerGains& g) { g.k1 = 0.0; }, "controller.k1 = 0", "k1 > 0"},
      {"k2 <= 0", [](ControllerGains& g) { g.k2 = -4.0; }, "controller.k2 = -4", "k2 > 0"},
      {"eta1 <= 0", [](ControllerGains& g) { g.eta1 = 0.0; }, "controller.eta1 = 0", "eta1 > 0"},
      {"eta2 <= 0", [](ControllerGains& g) { g.eta2 = 0.0; }, "controller.eta2 = 0", "eta2 > 0"},
      {"r2 >= 1", [](ControllerGains& g) { g.r2 = 1.0; }, "controller.r2 = 1", "0 < r2 < 1"},
      {"r2 <= 0", [](ControllerGains& g) { g.r2 = 0.0; }, "controller.r2 = 0", "0 < r2 < 1"},
      {"r3 >= 1", [](ControllerGains& g) { g.r3 = 1.5; }, "controller.r3 = 1.5", "0 < r3 < 1"},
      {"r3 <= 0", [](ControllerGains& g) { g.r3 = -0.1; }, "controller.r3 = -0.1", "0 < r3 < 1"},
      {"differentiator k1", [](ControllerGains& g) { g.differentiator.k1 = 0.0; },
       "controller.differentiator.k1 = 0", "k1 > 0"},
      {"differentiator k2", [](ControllerGains& g) { g.differentiator.k2 = -1.0; },
       "controller.differentiator.k2 = -1", "k2 > 0"},
      {"differentiator mu", [](ControllerGains& g) { g.differentiator.mu = 0.0; },
       "controller.differentiator.mu = 0", "mu > 0"},
      {"tau", [](ControllerGains& g) { g.differentiator.filter_tau_s = 0.0; },
       "controller.differentiator.filter_tau_s = 0", "filter_tau_s > 0"},
      {"substep", [](ControllerGains& g) { g.differentiator.max_substep_s = 0.0; },
       "controller.differentiator.max_substep_s = 0", "max_substep_s > 0"},
      {"NaN gain", [](ControllerGains& g) { g.k1 = std::nan(""); }, "controller.k1 = nan",
       "k1 > 0"},
  };
  for (const Violation& c : cases) {
    ControllerGains g;
    c.apply(g);
    const std::string msg = Rejection(g);
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.condition), std::string::npos) << c.name << ": " << msg;
  }
}

TEST(ValidateGains, PrefixesTheConfigPath) {
  ControllerGains g;
  g.observer.l3 = 1.0;
  const std::string msg = Rejection(g, "scenario.controller");
  EXPECT_EQ(msg.rfind("scenario.controller.observer.l3 = 1", 0), 0u) << msg;
}

TEST(FixedTimeBound, MatchesHandComputationForDefaultObserver1) {
  // l1, l2, l3 = 8, 5, 5, L = 1, p = 1.5, by hand:
  //   second factor: 1 + 6 / (4 (1 - sqrt(10)/8)) = 1 + 6 / (4 * 0.604715) = 3.480506
  //   paper eps = (2^(1/4) 8/5)^(1/2) = 1.902731^(1/2) = 1.379395
  //     first factor: 1/(2.5 * 1.379395^0.5) + 2 (2 * 1.379395)^(1/4) / 8
  //                 = 1/(2.5 * 1.174477) + 0.25 * 1.288783 = 0.340577 + 0.322196 = 0.662773
  //     t_o = 0.662773 * 3.480506 = 2.306785
  //   minimiser eps* = (2^(3/4) 8/5)^(1/0.75) = 2.690869^(4/3) = 3.742743
  //     first factor: 1/(2.5 * 1.934617) + 0.25 * (7.485485)^(1/4) = 0.206759 + 0.413519
  //                 = 0.620278;  t_o = 0.620278 * 3.480506 = 2.158881
  EXPECT_NEAR(PaperEpsilon(8, 5, 1.5), 1.379395, 1e-6);
  EXPECT_NEAR(FixedTimeBoundAt(8, 5, 5, 1, 1.5, 1.379395), 2.306785, 1e-5);
  EXPECT_NEAR(MinimisingEpsilon(8, 5, 1.5), 3.742743, 1e-6);
  EXPECT_NEAR(FixedTimeBound(8, 5, 5, 1, 1.5), 2.158881, 1e-5);
}

TEST(FixedTimeBound, IsTheMinimumOverEpsilon) {
  const double la = 6, lb = 2, lc = 4, L = 0.9, p = 1.5;
  const double best = FixedTimeBound(la, lb, lc, L, p);
  for (double eps = 0.05; eps < 50.0; eps *= 1.05) {
    EXPECT_GE(FixedTimeBoundAt(la, lb, lc, L, p, eps), best - 1e-12) << "eps = " << eps;
  }
  // And it is attained: a small perturbation of eps* changes t_o only to second order.
  const double eps = MinimisingEpsilon(la, lb, p);
  EXPECT_NEAR(FixedTimeBoundAt(la, lb, lc, L, p, eps * 1.001), best, 1e-5 * best);
  EXPECT_LT(best, FixedTimeBoundAt(la, lb, lc, L, p, PaperEpsilon(la, lb, p)));
}

TEST(FixedTimeBound, GrowsWithLAndRejectsInvalidGains) {
  EXPECT_LT(FixedTimeBound(8, 5, 5, 0.5, 1.5), FixedTimeBound(8, 5, 5, 1.0, 1.5));
  EXPECT_THROW(FixedTimeBound(8, 5, 5, 5.0, 1.5), std::invalid_argument);  // lc <= L
  EXPECT_THROW(FixedTimeBound(3, 5, 5, 1.0, 1.5), std::invalid_argument);  // la <= sqrt(2 lc)
  EXPECT_THROW(FixedTimeBound(8, 5, 5, 1.0, 1.0), std::invalid_argument);  // p <= 1
  EXPECT_THROW(FixedTimeBound(8, 0, 5, 1.0, 1.5), std::invalid_argument);  // lb <= 0
  EXPECT_THROW(FixedTimeBoundAt(8, 5, 5, 1.0, 1.5, 0.0), std::invalid_argument);
}

}  // namespace gains_test
}  // namespace hgv::control
