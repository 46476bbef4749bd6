#pragma once
// The mismatch made visible (issue 14 item 4): in lockstep, each step's feedback is compared with
// what the configured servo model (the shared actuator model with the servo-side faults) predicts
// from the commands that went on the bus. Open loop from the run's start, as the model-in-the-loop
// runner computes it: a servo that is not the configured one diverges, and each step beyond
// model_check.tolerance_deg is counted per surface (model_check.fatal: the run stops at the
// first). Allocation-free per step.

#include <array>
#include <cstdint>
#include <string>

#include "hgv/actuator/servo_model.h"
#include "hgv/can/can_mapping.h"

namespace hgv::can {

struct ModelCheckResult {
  std::array<uint64_t, kSurfaceCount> divergent_steps{};
  std::array<double, kSurfaceCount> max_error_deg{};
  uint64_t steps = 0;
  int64_t first_step = -1;  // first divergent step, its surface and values
  int first_surface = -1;
  double first_feedback_deg = 0.0, first_model_deg = 0.0;
  bool Diverged() const { return first_step >= 0; }
  std::string Describe() const;  // "rudder at step 12: 3.10 deg, the model 2.40 deg"
};

class ModelMonitor {
 public:
  ModelMonitor(const ModelCheckConfig& config, const actuator::ServoParams& params,
               const std::array<actuator::SurfaceFault, kSurfaceCount>& faults,
               double command_period_s, double servo_period_s);
  // Step k: `sent_rad` went on the bus, `feedback_rad` came back (the position at t_(k+1)).
  // Returns true if this step diverged.
  bool Check(uint64_t k, const std::array<double, kSurfaceCount>& sent_rad,
             const std::array<double, kSurfaceCount>& feedback_rad);
  const ModelCheckResult& result() const { return result_; }
  const ModelCheckConfig& config() const { return config_; }

 private:
  ModelCheckConfig config_;
  actuator::ActuatorSet model_;
  double period_s_;
  int substeps_;
  ModelCheckResult result_;
};

}  // namespace hgv::can
