#include "hgv/controller/gains.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hgv::control {
namespace {

// Throws unless ok, with "<where>.<key> = <value>: <condition>" so that a config error points at
// the offending entry.
void Require(bool ok, const std::string& where, const char* key, double value,
             const std::string& condition) {
  if (ok) return;
  std::ostringstream msg;
  msg.precision(10);
  msg << where << "." << key << " = " << value << ": " << condition;
  throw std::invalid_argument(msg.str());
}

std::string Num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

void RequirePositive(double value, const std::string& where, const char* key, const char* context) {
  Require(std::isfinite(value) && value > 0.0, where, key, value,
          std::string("requires ") + key + " > 0 (" + context + ")");
}

// Condition (23) for one observer pair; NaN fails every comparison and is rejected too.
void ValidateObserverPair(double la, double lb, double lc, double L, const std::string& w,
                          const char* na, const char* nb, const char* nc, const char* nL) {
  Require(std::isfinite(L) && L >= 0.0, w, nL, L,
          std::string("requires ") + nL + " >= 0 (bound on ||dDelta/dt||, NOTES.md item 6)");
  Require(std::isfinite(lc) && lc > 4.0 * L, w, nc, lc,
          std::string("condition (23) requires ") + nc + " > 4 " + nL + " = " + Num(4.0 * L) +
              " (" + nL + " = " + Num(L) + ")");
  Require(std::isfinite(lb) && lb > 0.0, w, nb, lb,
          std::string("condition (23) requires ") + nb + " > 0");
  const double min_la = std::sqrt(2.0 * lc);
  Require(std::isfinite(la) && la > min_la, w, na, la,
          std::string("condition (23) requires ") + na + " > sqrt(2 " + nc + ") = " + Num(min_la) +
              " (" + nc + " = " + Num(lc) + ")");
}

}  // namespace

void ValidateGains(const ControllerGains& g, const std::string& where) {
  const std::string obs = where + ".observer";
  const ObserverGains& o = g.observer;
  ValidateObserverPair(o.l1, o.l2, o.l3, o.L1, obs, "l1", "l2", "l3", "L1");
  ValidateObserverPair(o.l4, o.l5, o.l6, o.L2, obs, "l4", "l5", "l6", "L2");
  Require(std::isfinite(o.p) && o.p > 1.0, obs, "p", o.p, "observers (21)-(22) require p > 1");
  Require(std::isfinite(o.max_substep_s) && o.max_substep_s >= 0.0, obs, "max_substep_s",
          o.max_substep_s, "requires max_substep_s >= 0 (0: one step per control period)");

  RequirePositive(g.k1, where, "k1", "manifold (29)");
  RequirePositive(g.k2, where, "k2", "manifold (29)");
  RequirePositive(g.eta1, where, "eta1", "law (30)");
  RequirePositive(g.eta2, where, "eta2", "law (30)");
  Require(std::isfinite(g.r2) && g.r2 > 0.0 && g.r2 < 1.0, where, "r2", g.r2,
          "manifold (29) requires 0 < r2 < 1");
  Require(std::isfinite(g.r3) && g.r3 > 0.0 && g.r3 < 1.0, where, "r3", g.r3,
          "law (30) requires 0 < r3 < 1");
  const double r1 = g.r1();
  if (!(r1 > 0.0 && r1 < 1.0)) {
    const bool paper = g.r1_rule == R1Rule::kPaper;
    throw std::invalid_argument(
        where + ".r1_rule = " + (paper ? "paper" : "homogeneous") +
        " gives r1 = " + (paper ? "2 r2/(2 - r2) = " : "r2/(2 - r2) = ") + Num(r1) +
        " (r2 = " + Num(g.r2) + "): the proof of (34) requires 0 < r1 < 1" +
        (paper ? " (the paper's rule needs r2 < 2/3; r1_rule: homogeneous gives r2/(2 - r2))"
               : ""));
  }

  const std::string dif = where + ".differentiator";
  const DifferentiatorGains& d = g.differentiator;
  RequirePositive(d.k1, dif, "k1", "fixed-time differentiator");
  RequirePositive(d.k2, dif, "k2", "fixed-time differentiator");
  RequirePositive(d.mu, dif, "mu", "fixed-time differentiator");
  RequirePositive(d.filter_tau_s, dif, "filter_tau_s", "filtered derivative of z2");
  RequirePositive(d.max_substep_s, dif, "max_substep_s", "differentiator substep");
}

double FixedTimeBoundAt(double la, double lb, double lc, double L, double p, double epsilon) {
  const std::string w = "FixedTimeBound";
  Require(std::isfinite(L) && L >= 0.0, w, "L", L, "requires L >= 0");
  Require(std::isfinite(lc) && lc > L, w, "lc", lc, "eq. (28) requires lc > L = " + Num(L));
  Require(std::isfinite(lb) && lb > 0.0, w, "lb", lb, "eq. (28) requires lb > 0");
  Require(std::isfinite(la) && la > std::sqrt(2.0 * lc), w, "la", la,
          "eq. (28) requires la > sqrt(2 lc) = " + Num(std::sqrt(2.0 * lc)));
  Require(std::isfinite(p) && p > 1.0, w, "p", p, "eq. (28) requires p > 1");
  Require(std::isfinite(epsilon) && epsilon > 0.0, w, "epsilon", epsilon,
          "eq. (28) requires epsilon > 0");
  const double first = 1.0 / (lb * (p - 1.0) * std::pow(epsilon, p - 1.0)) +
                       2.0 * std::sqrt(std::sqrt(2.0 * epsilon)) / la;
  const double second = 1.0 + (lc + L) / ((lc - L) * (1.0 - std::sqrt(2.0 * lc) / la));
  return first * second;
}

double PaperEpsilon(double la, double lb, double p) {
  return std::pow(std::pow(2.0, 0.25) * la / lb, 1.0 / (p + 0.5));
}

double MinimisingEpsilon(double la, double lb, double p) {
  return std::pow(std::pow(2.0, 0.75) * la / lb, 1.0 / (p - 0.75));
}

double FixedTimeBound(double la, double lb, double lc, double L, double p) {
  // Validate before MinimisingEpsilon, whose pow would turn bad gains into NaN.
  FixedTimeBoundAt(la, lb, lc, L, p, 1.0);
  return FixedTimeBoundAt(la, lb, lc, L, p, MinimisingEpsilon(la, lb, p));
}

}  // namespace hgv::control
