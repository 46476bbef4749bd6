#pragma once
// One fixed-time sliding-mode observer pair of the paper, in vector form (NOTES.md item 8):
//   eq. (21): s = y1, s' = y2 + Delta_1,        (la, lb, lc) = (l1, l2, l3), Delta_hat = z2
//   eq. (22): s = y2, s' = a + b u + Delta_3,   (la, lb, lc) = (l4, l5, l6), Delta_hat = z4
// with e = s_hat - s and
//   s_hat'     = -la e/||e||^(1/2) - lb e ||e||^(p-1) + Delta_hat + known_rate
//   Delta_hat' = -lc e/||e||.
// Explicit Euler at the caller's step: Delta_hat then switches by about lc dt each step, which
// bounds how well it resolves Delta (see Advance). Delta_hat' is bounded by lc, so the convergence
// time is fixed (uniform) in the initial error of s_hat; an initial error in Delta_hat of size E
// needs at least E / (lc + L) to be removed (NOTES.md item 6: L bounds ||dDelta/dt||).

#include <Eigen/Core>

namespace hgv::control {

struct ObserverPairGains {
  double la, lb, lc, p;
};

class FixedTimeObserver {
 public:
  explicit FixedTimeObserver(const ObserverPairGains& gains) : gains_(gains) {}

  // Starts with s_hat = s (no output error) and Delta_hat = delta_hat0.
  void Initialize(const Eigen::Vector3d& s,
                  const Eigen::Vector3d& delta_hat0 = Eigen::Vector3d::Zero());
  // Sets both states directly (tests, or restoring a snapshot).
  void SetState(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& delta_hat);

  // Right-hand side at the current states for the measured s: returns Delta_hat' and writes s_hat'.
  Eigen::Vector3d Rates(const Eigen::Vector3d& s, const Eigen::Vector3d& known_rate,
                        Eigen::Vector3d* s_hat_rate) const;

  // One explicit-Euler step of length dt_s from the current states, measured s and known rate.
  void Step(const Eigen::Vector3d& s, const Eigen::Vector3d& known_rate, double dt_s);

  // Advances over one sampling interval of length dt_s from the samples (s0, known0) at its start
  // to (s1, known1) at its end, in `substeps` Euler steps on the linearly interpolated samples.
  // substeps = 1 is Step(s0, known0, dt_s). More substeps shrink the switching of Delta_hat, which
  // moves by lc h per step h, and with it the bias that switching leaves in its mean.
  void Advance(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1, const Eigen::Vector3d& known0,
               const Eigen::Vector3d& known1, double dt_s, int substeps);

  const Eigen::Vector3d& s_hat() const { return s_hat_; }
  const Eigen::Vector3d& delta_hat() const { return delta_hat_; }
  bool initialized() const { return initialized_; }
  void Reset() { initialized_ = false; }

 private:
  ObserverPairGains gains_;
  Eigen::Vector3d s_hat_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d delta_hat_ = Eigen::Vector3d::Zero();
  bool initialized_ = false;
};

}  // namespace hgv::control
