#pragma once
// Uniform (fixed-time) robust exact differentiator of Cruz-Zavala, Moreno and Fridman (2011),
// applied per component to z2 to obtain dz2/dt for the law (30) (Remark 13, NOTES.md item 9):
//   e = w0 - f
//   w0' = -k1 phi1(e) + w1,   phi1(e) = |e|^(1/2) sign(e) + mu |e|^(3/2) sign(e)
//   w1' = -k2 phi2(e),        phi2(e) = 1/2 sign(e) + 2 mu e + 3/2 mu^2 |e|^2 sign(e)
// w1 estimates f'. The signal is sampled once per control period; between samples it is linearly
// interpolated and the differentiator is Euler-integrated in substeps no longer than max_substep_s,
// because the mu-terms make it stiff for large e and one explicit step per period would diverge.

#include <Eigen/Core>

#include "hgv/controller/gains.h"

namespace hgv::control {

class FixedTimeDifferentiator {
 public:
  FixedTimeDifferentiator(double k1, double k2, double mu, double max_substep_s);
  explicit FixedTimeDifferentiator(const DifferentiatorGains& gains);

  // Starts at w0 = f, w1 = df0.
  void Initialize(const Eigen::Vector3d& f, const Eigen::Vector3d& df0 = Eigen::Vector3d::Zero());
  // Advances from the previous sample to the new sample f taken dt_s later; returns the estimate
  // of f' at the new sample. The first call initialises and returns zero.
  const Eigen::Vector3d& Update(const Eigen::Vector3d& f, double dt_s);

  const Eigen::Vector3d& value() const { return w0_; }
  const Eigen::Vector3d& derivative() const { return w1_; }
  bool initialized() const { return initialized_; }
  void Reset() { initialized_ = false; }

 private:
  double k1_, k2_, mu_, max_substep_s_;
  Eigen::Vector3d w0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w1_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_f_ = Eigen::Vector3d::Zero();
  bool initialized_ = false;
};

}  // namespace hgv::control
