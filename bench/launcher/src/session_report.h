#pragma once
// What a finished session prints and writes after its summary.json: the scenario line, the sigma
// table with warnings for incomplete runs, the merged latency report (real-time mode). Private to
// the launcher library.

#include <string>
#include <vector>

#include "hgv/can/can_mapping.h"
#include "hgv/launcher/bench_summary.h"

namespace hgv::launcher {

// "scenario <name> (<file>), <duration> s, noise seed <n>, <mode> over DDS ..., <wall> s wall"
void PrintSessionLine(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                      const SessionOptions& options, const can::BusConfig& bus, double wall_s);

// The sigma table of the runs that recorded a step, and a warning for each incomplete one.
void PrintSigmas(const bench::ScenarioConfig& config, const std::vector<bench::RunResult>& results,
                 const std::vector<RunStats>& stats);

// One line when any reader dropped samples of a writer the bench does not expect (integrity
// without security), and a warning per participant name announced twice.
void PrintIntegrity(const nlohmann::json& summary);

// Real-time mode: every hop of every run merged into latency.json, the histogram and its PNG,
// the table. Across hosts each participant's records corrected by its host's measured clock
// offset (clock_offset.h), which latency.json states. Returns "" or what failed (printed too).
std::string MergeRunLatency(const bench::BenchConfig& bench, const SessionOptions& options,
                            const can::BusConfig& bus, const std::vector<RunStats>& stats,
                            const nlohmann::json& clock_offsets = nullptr);

// bench/report/scripts/plot_run.py on the run folder (its output in logs/plots.log).
void DrawRunFigures(const std::string& out_dir);

}  // namespace hgv::launcher
