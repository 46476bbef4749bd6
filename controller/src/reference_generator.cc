#include "hgv/controller/reference_generator.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "hgv/units.h"

namespace hgv::control {
namespace {

constexpr const char* kChannelName[3] = {"mu", "alpha", "beta"};

// Closed-form solution of e'' + 2 wn e' + wn^2 e = 0 (e = x - c) over h:
// e(t) = (e0 + (v0 + wn e0) t) exp(-wn t).
void AdvanceExact(double c, double wn, double h, double decay, double* x, double* v) {
  const double e0 = *x - c;
  const double b = *v + wn * e0;
  *x = c + (e0 + b * h) * decay;
  *v = (*v - wn * b * h) * decay;
}

}  // namespace

ReferenceProfile PaperReferenceProfile() {
  ReferenceProfile p;
  p.channel[0] = {{0.0, 0.0}, {2.0, 10.0 * kDegToRad}, {10.0, -10.0 * kDegToRad}, {16.0, 0.0}};
  p.channel[1] = {{0.0, 2.0 * kDegToRad}, {1.0, 6.0 * kDegToRad}, {12.0, 4.0 * kDegToRad}};
  p.channel[2] = {{0.0, 0.0}};
  p.omega_n_radps = 2.0;
  return p;
}

ReferenceGenerator::ReferenceGenerator(const ReferenceProfile& profile) : profile_(profile) {
  if (!(std::isfinite(profile_.omega_n_radps) && profile_.omega_n_radps > 0.0)) {
    std::ostringstream msg;
    msg << "ReferenceProfile.omega_n_radps = " << profile_.omega_n_radps << ": must be > 0";
    throw std::invalid_argument(msg.str());
  }
  for (int i = 0; i < 3; ++i) {
    const auto& steps = profile_.channel[i];
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const bool ordered = k == 0 || steps[k].t_s >= steps[k - 1].t_s;
      if (!std::isfinite(steps[k].t_s) || !std::isfinite(steps[k].value_rad) || !ordered) {
        std::ostringstream msg;
        msg << "ReferenceProfile channel " << kChannelName[i] << " step " << k
            << " (t_s = " << steps[k].t_s << ", value_rad = " << steps[k].value_rad
            << "): times must be finite and non-decreasing, values finite";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  Reset();
}

void ReferenceGenerator::Reset() {
  for (int i = 0; i < 3; ++i) {
    ref_.x1d[i] = CommandAt(i, 0.0);
    ref_.x1d_dot[i] = 0.0;
    ref_.x1d_ddot[i] = 0.0;
  }
}

double ReferenceGenerator::CommandAt(int channel, double t_s) const {
  const auto& steps = profile_.channel[channel];
  if (steps.empty()) return 0.0;
  double value = steps.front().value_rad;
  for (const CommandStep& s : steps) {
    if (s.t_s > t_s) break;
    value = s.value_rad;
  }
  return value;
}

double ReferenceGenerator::NextSwitchAfter(int channel, double t_s) const {
  for (const CommandStep& s : profile_.channel[channel]) {
    if (s.t_s > t_s) return s.t_s;
  }
  return std::numeric_limits<double>::infinity();
}

const Reference& ReferenceGenerator::Step(double t_s, double dt_s) {
  const double wn = profile_.omega_n_radps;
  const double t_end = t_s + dt_s;
  for (int i = 0; i < 3; ++i) {
    double x = ref_.x1d[i], v = ref_.x1d_dot[i];
    double t = t_s;
    if (NextSwitchAfter(i, t) >= t_end) {  // no command step inside: one whole step of dt_s
      if (dt_s != whole_step_s_) {
        whole_step_s_ = dt_s;
        whole_step_decay_ = std::exp(-wn * dt_s);
      }
      AdvanceExact(CommandAt(i, t), wn, dt_s, whole_step_decay_, &x, &v);
      t = t_end;
    }
    while (t < t_end) {
      const double t_next = std::fmin(NextSwitchAfter(i, t), t_end);
      const double h = t_next - t;
      AdvanceExact(CommandAt(i, t), wn, h, std::exp(-wn * h), &x, &v);
      t = t_next;
    }
    ref_.x1d[i] = x;
    ref_.x1d_dot[i] = v;
    ref_.x1d_ddot[i] = wn * wn * (CommandAt(i, t_end) - x) - 2.0 * wn * v;
  }
  return ref_;
}

}  // namespace hgv::control
