#pragma once
// Classical fixed-step fourth-order Runge-Kutta, for any Eigen vector type. No allocation when the
// vector type is fixed-size.

namespace hgv::plant {

// One step of x' = f(t, x) from (t, x) with step h.
template <typename Vector, typename F>
Vector Rk4Step(const F& f, double t, const Vector& x, double h) {
  const Vector k1 = f(t, x);
  const Vector k2 = f(t + 0.5 * h, Vector(x + 0.5 * h * k1));
  const Vector k3 = f(t + 0.5 * h, Vector(x + 0.5 * h * k2));
  const Vector k4 = f(t + h, Vector(x + h * k3));
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace hgv::plant
