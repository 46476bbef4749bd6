#pragma once
// The distributed bench against the model-in-the-loop runner: the same scenario and seed re-run
// in process over the steps each bench run recorded. Lockstep must reproduce it to the last
// digit when the actuators are in the plant; over CAN the difference is the 0.01 deg position
// quantization of the servo protocol.

#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "hgv/mil/closed_loop.h"

namespace hgv::report {

// {"<controller>": {"sigma_deg": [3], "compared_steps": n, "lockstep_minus_mil_pct": [3]}} for
// every run that recorded a step; 100 (bench - MIL) / MIL per channel. `schedule`: the bench's
// (bench.realtime.schedule), which the MIL run reproduces (pipelined: its one-step delay).
nlohmann::json CompareWithMil(const bench::ScenarioConfig& config,
                              const std::vector<bench::RunResult>& results,
                              bench::Schedule schedule = bench::Schedule::kChain);

// The table of summary["model_in_the_loop"] (nothing if the summary has none).
void PrintMilComparison(std::ostream& out, const nlohmann::json& summary);

}  // namespace hgv::report
