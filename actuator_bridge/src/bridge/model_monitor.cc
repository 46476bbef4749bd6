#include "hgv/can/model_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hgv/units.h"

namespace hgv::can {

std::string ModelCheckResult::Describe() const {
  if (!Diverged()) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s at step %lld: %.3f deg, the servo model %.3f deg",
                SurfaceName(first_surface), static_cast<long long>(first_step), first_feedback_deg,
                first_model_deg);
  return buf;
}

ModelMonitor::ModelMonitor(const ModelCheckConfig& config, const actuator::ServoParams& params,
                           const std::array<actuator::SurfaceFault, kSurfaceCount>& faults,
                           double command_period_s, double servo_period_s)
    : config_(config),
      model_(params, faults),
      period_s_(command_period_s),
      substeps_(std::max(1, static_cast<int>(std::lround(command_period_s / servo_period_s)))) {}

bool ModelMonitor::Check(uint64_t k, const std::array<double, kSurfaceCount>& sent_rad,
                         const std::array<double, kSurfaceCount>& feedback_rad) {
  const double dt = period_s_ / substeps_;
  const Eigen::Vector3d u(sent_rad[0], sent_rad[1], sent_rad[2]);
  for (int s = 0; s < substeps_; ++s) model_.Step(u, k * period_s_ + s * dt, dt);
  const Eigen::Vector3d predicted = model_.positions_rad();
  ++result_.steps;
  bool diverged = false;
  for (int i = 0; i < kSurfaceCount; ++i) {
    const double err_deg = std::fabs(feedback_rad[i] - predicted[i]) / kDegToRad;
    result_.max_error_deg[i] = std::max(result_.max_error_deg[i], err_deg);
    if (err_deg <= config_.tolerance_deg) continue;
    ++result_.divergent_steps[i];
    if (!result_.Diverged()) {
      result_.first_step = static_cast<int64_t>(k);
      result_.first_surface = i;
      result_.first_feedback_deg = feedback_rad[i] / kDegToRad;
      result_.first_model_deg = predicted[i] / kDegToRad;
    }
    diverged = true;
  }
  return diverged;
}

}  // namespace hgv::can
