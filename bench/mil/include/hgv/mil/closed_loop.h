#pragma once
// Model-in-the-loop: plant, actuators and one controller in one process, in the loop order the
// distributed lockstep bench reproduces step for step:
//   x_k -> measurement m_k -> reference r_k -> u_k = controller(m_k, r_k)
//       -> for each plant substep: d = actuators(u_k) ; x = RK4(x, d held)
// or, on the pipelined schedule (bench.realtime.schedule: pipelined), with the one-step delay of
// the bench's plant, which integrates step k with the servo positions that answered u_{k-1}:
//       -> d_k = actuators(u_k) once per step ; x = RK4(x, d_{k-1} held)   (d_{-1}: the start)
// sigma_i of eq. (44) is accumulated on the true (noise-free) tracking error x1 - x1d, in degrees.
// The steps and the record are bench/loop's, the same code the participants and the recorder run.

#include <cstdint>

#include "hgv/config/realtime_config.h"
#include "hgv/config/scenario_config.h"
#include "hgv/loop/run_record.h"

namespace hgv::bench {

struct RunOptions {
  ControllerKind controller = ControllerKind::kProposed;
  std::uint64_t noise_seed = 1;
  plant::ModelUncertainty uncertainty;  // the plant's dispersions for this run
  bool record_history = true;
  double history_period_s = 0.01;        // decimation of the recorded time histories
  Schedule schedule = Schedule::kChain;  // the bench schedule to reproduce
};

RunResult RunClosedLoop(const ScenarioConfig& config, const RunOptions& options);

// Options of the configured single run for one controller (noise seed and uncertainty from config).
RunOptions DefaultRunOptions(const ScenarioConfig& config, ControllerKind controller);

}  // namespace hgv::bench
