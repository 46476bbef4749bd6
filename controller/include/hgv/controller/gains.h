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
};

struct ControllerGains {
  double k1 = 4.0, k2 = 4.0;
  double r2 = 0.8;  // r1 = 2 r2 / (2 - r2)
  double eta1 = 2.0, eta2 = 0.5;
  double r3 = 0.8;
  ObserverGains observer;
  DifferentiatorGains differentiator;
  Dz2Source dz2_source = Dz2Source::kFixedTimeDifferentiator;
  // false: the comparison "FTC without fixed-time observer" (z2 = z4 = dz2/dt = 0, NOTES.md).
  bool use_observer = true;

  double r1() const { return 2.0 * r2 / (2.0 - r2); }
};

// Throws std::invalid_argument naming the offending gain if condition (23) or the ranges of
// (29)-(30) are violated (k > 0, 0 < r2, r3 < 1, p > 1, ...). `where` prefixes the message
// (e.g. the config path "controller.observer").
void ValidateGains(const ControllerGains& gains, const std::string& where = "controller");

// Fixed-time bound t_o of eq. (28) for one observer (l_a, l_b, l_c) = (l1, l2, l3) or (l4, l5, l6),
// bound L on the derivative of Delta, exponent p, minimised over epsilon at
// epsilon = (2^(1/4) l_a / l_b)^(1/(p + 1/2)).
double FixedTimeBound(double la, double lb, double lc, double L, double p);

}  // namespace hgv::control
