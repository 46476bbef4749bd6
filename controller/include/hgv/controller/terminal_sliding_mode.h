#pragma once
// The integral terminal sliding manifold (29) and the feedback part of the law (30):
//   S = y~2 + integral_0^t (k1 sig(y~1, r1) + k2 sig(y~2, r2)) dt          (29)
//   u = -b^-1 (a + z4 + dz2/dt + v),
//   v = k1 sig(y~1, r1) + k2 sig(y~2, r2) + eta1 S + eta2 sig(S, r3)       (30)
// with y~1 = y1, y~2 = y2 + z2 and sig(x, r) = ||x||^r x/||x|| (NOTES.md items 7, 8).
// The integral is advanced by explicit Euler.

#include <Eigen/Core>

#include "hgv/controller/gains.h"

namespace hgv::control {

class TerminalSlidingMode {
 public:
  struct Terms {
    Eigen::Vector3d S;      // manifold (29) at the current integral
    Eigen::Vector3d reach;  // k1 sig(y~1, r1) + k2 sig(y~2, r2), the integrand of (29)
    Eigen::Vector3d v;      // everything of (30) inside the bracket except a, z4, dz2/dt
  };

  explicit TerminalSlidingMode(const ControllerGains& gains);

  Terms Evaluate(const Eigen::Vector3d& y1_tilde, const Eigen::Vector3d& y2_tilde) const;
  // Integral of (29) over one period of length dt_s with the integrand held (explicit Euler).
  void Advance(const Terms& terms, double dt_s) { integral_ += dt_s * terms.reach; }

  const Eigen::Vector3d& integral() const { return integral_; }
  void Reset() { integral_.setZero(); }

 private:
  double k1_, k2_, r1_, r2_, eta1_, eta2_, r3_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
};

}  // namespace hgv::control
