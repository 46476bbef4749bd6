#pragma once
// Model-in-the-loop: plant, actuators and one controller in one process, in the loop order the
// distributed lockstep bench reproduces step for step:
//   x_k -> measurement m_k -> reference r_k -> u_k = controller(m_k, r_k)
//       -> for each plant substep: d = actuators(u_k) ; x = RK4(x, d held)
// sigma_i of eq. (44) is accumulated on the true (noise-free) tracking error x1 - x1d, in degrees.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hgv/actuator/servo_model.h"
#include "hgv/config/scenario_config.h"

namespace hgv::bench {

struct RunOptions {
  ControllerKind controller = ControllerKind::kProposed;
  std::uint64_t noise_seed = 1;
  plant::ModelUncertainty uncertainty;  // the plant's dispersions for this run
  bool record_history = true;
  double history_period_s = 0.01;  // decimation of the recorded time histories
};

// One recorded instant. Angles in radians (converted to degrees by the writers).
struct HistorySample {
  double t_s;
  Eigen::Vector3d x1_true, x1_ref, x1_measured;
  Eigen::Vector3d body_rates_radps;
  Eigen::Vector3d command_rad, deflection_rad;
  Eigen::Vector3d delta1_hat, delta1_true, delta3_hat, delta3_true;
  Eigen::Vector3d sliding_S;
  std::array<double, 3> fault_gain, fault_bias_rad;
  double altitude_m, V_mps, mach, dynamic_pressure_Pa;
};

struct RunResult {
  ControllerKind controller;
  std::array<double, 3> sigma_deg{};  // eq. (44): [mu, alpha, beta]
  std::array<actuator::SaturationRecord, 3> saturation{};
  bool diverged = false;              // state left the model's envelope; sigma then covers up to there
  double diverged_at_s = -1.0;
  double simulated_s = 0.0;
  std::uint64_t control_steps = 0;
  std::uint32_t non_finite_replaced = 0;
  std::uint64_t aero_clamped_steps = 0;  // control steps in which the aero fits clamped an input
  std::vector<HistorySample> history;
};

RunResult RunClosedLoop(const ScenarioConfig& config, const RunOptions& options);

// Options of the configured single run for one controller (noise seed and uncertainty from config).
RunOptions DefaultRunOptions(const ScenarioConfig& config, ControllerKind controller);

}  // namespace hgv::bench
