#pragma once
// Gains of the observers (21)-(22), the sliding manifold (29) and the law (30).
// Defaults are the stable set of NOTES.md ("What an independent implementation showed").

#include <string>

namespace hgv::control {

// How dz2/dt enters the law (30) (Remark 13, NOTES.md item 9).
enum class Dz2Source {
  kFixedTimeDifferentiator,  // robust exact fixed-time differentiator of z2 (default)
  kFilteredDerivative,       // first-order filtered finite difference, time constant tau
  kObserverDirect,           // the observer's own right-hand side -l3 e1/||e1||
};

struct ObserverGains {
  double l1 = 8.0, l2 = 5.0, l3 = 5.0;  // Delta_1 observer (21)
  double l4 = 6.0, l5 = 2.0, l6 = 4.0;  // Delta_3 observer (22)
  double p = 1.5;                       // p > 1
  // Bounds on ||dDelta_1/dt|| and ||dDelta_3/dt|| that condition (23) uses (NOTES.md item 6).
  double L1 = 1.0;
  double L2 = 0.9;
  // Longest Euler substep of the observers within a control period, on linearly interpolated
  // measurements. 0: one explicit-Euler step per control period (the scheme NOTES.md's figures
  // used). The observers' estimates switch by l3 dt (l6 dt) per step, and the mean of that
  // switching is biased by up to that much: at 5 ms, l3 dt = 0.025 rad/s exceeds the HGV's
  // Delta_1, so substeps matter at the longer control periods.
  double max_substep_s = 0.0;
};

struct DifferentiatorGains {
  // Fixed-time robust exact differentiator (Cruz-Zavala, Moreno, Fridman 2011 form), per component:
  //   e = w0 - z2
  //   w0' = -k1 phi1(e) + w1,   phi1(e) = |e|^(1/2) sign(e) + mu |e|^(3/2) sign(e)
  //   w1' = -k2 phi2(e),        phi2(e) = 1/2 sign(e) + 2 mu e + 3/2 mu^2 |e|^2 sign(e)
  double k1 = 15.0;
  double k2 = 60.0;
  double mu = 1.0;
  double filter_tau_s = 0.02;  // for kFilteredDerivative
  // Longest Euler substep of the differentiator within one control period (it is stiff for large
  // e).
  double max_substep_s = 2.0e-4;
};

// Exponent r1 of the manifold (29). The paper prints r1 = 2 r2/(2 - r2) (> 1 for r2 > 2/3), but the
// reduced dynamics (37) are homogeneous of negative degree, hence finite-time stable, only for
// r1 = r2/(2 - r2) (Bhat and Bernstein 2005); with the paper's r1 the tracking error on S = 0
// decays algebraically, not in finite time, and the proof of (34) needs 0 < r1 < 1 as well: the
// homogeneous rule is the default; the printed one stays available for r2 < 2/3 (NOTES.md item 13).
enum class R1Rule {
  kPaper,        // r1 = 2 r2 / (2 - r2)
  kHomogeneous,  // r1 = r2 / (2 - r2)
};

struct ControllerGains {
  double k1 = 4.0, k2 = 4.0;
  double r2 = 0.8;  // r1 from r1_rule
  double eta1 = 2.0, eta2 = 0.5;
  double r3 = 0.8;
  ObserverGains observer;
  DifferentiatorGains differentiator;
  Dz2Source dz2_source = Dz2Source::kFixedTimeDifferentiator;
  // false: the comparison "FTC without fixed-time observer" (z2 = z4 = dz2/dt = 0, NOTES.md).
  bool use_observer = true;
  R1Rule r1_rule = R1Rule::kHomogeneous;

  double r1() const { return (r1_rule == R1Rule::kPaper ? 2.0 : 1.0) * r2 / (2.0 - r2); }
};

// Throws std::invalid_argument naming the offending gain if condition (23) or the ranges of
// (29)-(30) are violated (k > 0, 0 < r1, r2, r3 < 1, p > 1, ...); an r1 outside (0, 1) is
// reported against r1_rule, the key that chose it. `where` prefixes the message
// (e.g. the config path "controller.observer").
void ValidateGains(const ControllerGains& gains, const std::string& where = "controller");

// Right-hand side of eq. (28) for one observer (l_a, l_b, l_c) = (l1, l2, l3) or (l4, l5, l6),
// bound L on ||dDelta/dt|| (NOTES.md item 6), exponent p and a free epsilon > 0:
//   t_o(eps) = (1/(l_b (p-1) eps^(p-1)) + 2 (sqrt(2 eps))^(1/2) / l_a)
//              * (1 + (l_c + L) / ((l_c - L)(1 - sqrt(2 l_c)/l_a))).
// Throws std::invalid_argument unless l_a > sqrt(2 l_c), l_b > 0, l_c > L >= 0, p > 1, eps > 0.
double FixedTimeBoundAt(double la, double lb, double lc, double L, double p, double epsilon);

// The epsilon the paper states as the minimiser, (2^(1/4) l_a / l_b)^(1/(p + 1/2)).
double PaperEpsilon(double la, double lb, double p);
// The actual minimiser of (28) as printed: d/deps of A eps^(1-p) + B eps^(1/4) = 0 gives
// eps* = (2^(3/4) l_a / l_b)^(1/(p - 3/4)). The paper's epsilon differs from it.
double MinimisingEpsilon(double la, double lb, double p);

// Fixed-time bound t_o of eq. (28), minimised over epsilon (at MinimisingEpsilon; the value at the
// paper's epsilon is larger and equally valid).
double FixedTimeBound(double la, double lb, double lc, double L, double p);

}  // namespace hgv::control
