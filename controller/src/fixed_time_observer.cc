#include "hgv/controller/fixed_time_observer.h"

#include <cmath>

namespace hgv::control {

void FixedTimeObserver::Initialize(const Eigen::Vector3d& s, const Eigen::Vector3d& delta_hat0) {
  SetState(s, delta_hat0);
}

void FixedTimeObserver::SetState(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& delta_hat) {
  s_hat_ = s_hat;
  delta_hat_ = delta_hat;
  initialized_ = true;
}

Eigen::Vector3d FixedTimeObserver::Rates(const Eigen::Vector3d& s,
                                         const Eigen::Vector3d& known_rate,
                                         Eigen::Vector3d* s_hat_rate) const {
  // sig(e, 1/2) = e/||e||^(1/2), sig(e, p) = ||e||^(p-1) e and e/||e|| from one norm: the
  // observers run several substeps per control period, and pow was a fifth of a whole run.
  const Eigen::Vector3d e = s_hat_ - s;
  const double n = e.norm();
  if (!(n > 0.0)) {  // x/||x|| = 0 at x = 0 (NOTES.md item 8)
    *s_hat_rate = delta_hat_ + known_rate;
    return Eigen::Vector3d::Zero();
  }
  const double root = std::sqrt(n);
  const double inv_root = 1.0 / root;
  const double high = gains_.p == 1.5 ? root : std::pow(n, gains_.p - 1.0);  // ||e||^(p-1)
  *s_hat_rate = (-gains_.la * inv_root - gains_.lb * high) * e + delta_hat_ + known_rate;
  return (-gains_.lc * inv_root * inv_root) * e;
}

void FixedTimeObserver::Step(const Eigen::Vector3d& s, const Eigen::Vector3d& known_rate,
                             double dt_s) {
  if (!initialized_) Initialize(s);
  Eigen::Vector3d s_hat_rate;
  const Eigen::Vector3d delta_hat_rate = Rates(s, known_rate, &s_hat_rate);
  s_hat_ += dt_s * s_hat_rate;
  delta_hat_ += dt_s * delta_hat_rate;
}

void FixedTimeObserver::Advance(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1,
                                const Eigen::Vector3d& known0, const Eigen::Vector3d& known1,
                                double dt_s, int substeps) {
  const int n = substeps < 1 ? 1 : substeps;
  const double h = dt_s / n;
  for (int j = 0; j < n; ++j) {
    const double tau = static_cast<double>(j) / n;
    Step(s0 + tau * (s1 - s0), known0 + tau * (known1 - known0), h);
  }
}

}  // namespace hgv::control
