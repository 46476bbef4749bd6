#include "hgv/controller/fixed_time_differentiator.h"

#include <algorithm>
#include <cmath>

namespace hgv::control {
namespace {

double Sign(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

FixedTimeDifferentiator::FixedTimeDifferentiator(double k1, double k2, double mu,
                                                 double max_substep_s)
    : k1_(k1), k2_(k2), mu_(mu), max_substep_s_(max_substep_s) {}

FixedTimeDifferentiator::FixedTimeDifferentiator(const DifferentiatorGains& gains)
    : FixedTimeDifferentiator(gains.k1, gains.k2, gains.mu, gains.max_substep_s) {}

void FixedTimeDifferentiator::Initialize(const Eigen::Vector3d& f, const Eigen::Vector3d& df0) {
  w0_ = f;
  w1_ = df0;
  last_f_ = f;
  initialized_ = true;
}

const Eigen::Vector3d& FixedTimeDifferentiator::Update(const Eigen::Vector3d& f, double dt_s) {
  if (!initialized_ || !(dt_s > 0.0)) {
    Initialize(f, initialized_ ? w1_ : Eigen::Vector3d::Zero());
    return w1_;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / max_substep_s_ - 1e-9)));
  const double h = dt_s / n;
  for (int k = 1; k <= n; ++k) {
    // The signal at the start of the substep, interpolated between the two samples.
    const Eigen::Vector3d fk = last_f_ + (static_cast<double>(k - 1) / n) * (f - last_f_);
    for (int i = 0; i < 3; ++i) {
      const double e = w0_[i] - fk[i];
      const double ae = std::abs(e);
      const double se = Sign(e);
      const double sqrt_ae = std::sqrt(ae);
      const double phi1 = sqrt_ae * se + mu_ * ae * sqrt_ae * se;
      const double phi2 = 0.5 * se + 2.0 * mu_ * e + 1.5 * mu_ * mu_ * ae * ae * se;
      w0_[i] += h * (-k1_ * phi1 + w1_[i]);
      w1_[i] += h * (-k2_ * phi2);
    }
  }
  last_f_ = f;
  return w1_;
}

}  // namespace hgv::control
