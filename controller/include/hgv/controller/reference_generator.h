#pragma once
// Piecewise-constant attitude commands through a critically damped second-order filter
// (NOTES.md defaults, omega_n = 2 rad/s), which yields x1d, dx1d/dt and d2x1d/dt2.

#include <vector>

#include <Eigen/Core>

namespace hgv::control {

struct CommandStep {
  double t_s;
  double value_rad;
};

struct ReferenceProfile {
  // One schedule per channel [mu, alpha, beta]; the value at t is the last step with t_s <= t.
  std::vector<CommandStep> channel[3];
  double omega_n_radps = 2.0;
};

struct Reference {
  Eigen::Vector3d x1d = Eigen::Vector3d::Zero();
  Eigen::Vector3d x1d_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d x1d_ddot = Eigen::Vector3d::Zero();
};

// NOTES.md default profile: alpha 2 -> 6 deg at 1 s -> 4 deg at 12 s; mu 0 -> +10 at 2 s -> -10 at
// 10 s -> 0 at 16 s; beta 0.
ReferenceProfile PaperReferenceProfile();

// Each channel's filter, x'' = wn^2 (c - x) - 2 wn x', is advanced in closed form for the
// piecewise-constant c, splitting a step at every command switch inside it, so the result is exact
// (to rounding) at any step size. Before a channel's first step its first value applies.
class ReferenceGenerator {
 public:
  // Filter states start at rest at each channel's initial command (its value at t = 0).
  // Throws std::invalid_argument if omega_n is not positive or a schedule's times are not
  // non-decreasing and finite.
  explicit ReferenceGenerator(const ReferenceProfile& profile);
  // Advances the filter exactly (closed-form discretisation) from t_s to t_s + dt_s and returns the
  // reference at the new time. Allocates nothing.
  const Reference& Step(double t_s, double dt_s);
  const Reference& current() const { return ref_; }
  void Reset();

 private:
  double CommandAt(int channel, double t_s) const;
  double NextSwitchAfter(int channel, double t_s) const;

  ReferenceProfile profile_;
  Reference ref_;
  // exp(-wn dt) of the last whole step: the step length repeats, and exp was 3 % of a run.
  double whole_step_s_ = -1.0, whole_step_decay_ = 1.0;
};

}  // namespace hgv::control
