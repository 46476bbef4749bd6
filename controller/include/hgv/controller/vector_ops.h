#pragma once
// The multivariable operations of (21), (22), (29) and (30) on 3-vectors (NOTES.md item 8): the
// Euclidean norm replaces the per-component sign, and x/||x|| is defined as 0 at x = 0 so that the
// discontinuous terms are well defined at the origin.

#include <cmath>

#include <Eigen/Core>

namespace hgv::control {

// sig(x, r) = ||x||^r x/||x||; sig(0, r) = 0. sig(x, 0) is the unit vector x/||x||, sig(x, 1) = x.
inline Eigen::Vector3d Sig(const Eigen::Vector3d& x, double r) {
  const double n = x.norm();
  if (!(n > 0.0)) return Eigen::Vector3d::Zero();
  return (std::pow(n, r) / n) * x;
}

// x/||x||, 0 at x = 0.
inline Eigen::Vector3d Unit(const Eigen::Vector3d& x) {
  return Sig(x, 0.0);
}

}  // namespace hgv::control
