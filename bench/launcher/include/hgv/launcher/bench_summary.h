#pragma once
// The distributed bench's summary.json: the model-in-the-loop runner's summary of what was
// recorded, plus mode, environment and CAN interface, per-run timing and errors, and the same
// scenario re-run by the model-in-the-loop runner for comparison (hgv/report/mil_comparison.h).

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hgv/config/run_plan.h"
#include "hgv/launcher/session.h"
#include "hgv/mil/closed_loop.h"

namespace hgv::launcher {

struct RunStats {
  bench::ControllerKind controller = bench::ControllerKind::kProposed;
  double ready_s = 0.0;  // processes started to all matched and ready
  int start_attempts = 1;  // starts it took (supervision.start_attempts)
  std::vector<std::string> stalled_starts;  // why each start before the last one was given up
  double run_s = 0.0;    // start command to the last step recorded
  std::uint64_t steps = 0;
  std::uint64_t deadline_misses = 0;
  std::string error;
  std::map<std::string, std::string> last_detail;  // each participant's last heartbeat detail
  nlohmann::json fault_injection;  // what the injector acknowledged (FaultCommander::Summary)
  nlohmann::json can;  // the CAN side's exit reports: bridge (counters, run start), servo emulator
  // Integrity without security, per participant: samples dropped per topic and origin, the
  // origin of the start and stop each obeyed, the faults applied and who asked for them.
  nlohmann::json integrity;
  // bench.hosts' discovery server at the end of the run: "running", or how it ended; null: none
  nlohmann::json discovery_server;
};

// Writes <out_dir>/summary.json and returns it.
nlohmann::json WriteSummary(const config::RunPlan& plan, const SessionOptions& options,
                            const std::vector<bench::RunResult>& results,
                            const std::vector<RunStats>& stats, double wall_s,
                            const nlohmann::json& clock_offsets = nullptr,
                            const nlohmann::json& links = nullptr);

}  // namespace hgv::launcher
