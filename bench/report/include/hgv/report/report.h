#pragma once
// Run folder output: time histories as CSV, summary.json, the printed sigma table.

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hgv/mil/closed_loop.h"
#include "hgv/mil/monte_carlo.h"

namespace hgv::bench {

// <dir>/history_<controller>.csv, degrees and SI; one row per recorded sample.
void WriteHistoryCsv(const RunResult& result, const std::string& path);
// <dir>/monte_carlo.csv: one row per run with its draw and both controllers' sigmas.
void WriteMonteCarloCsv(const MonteCarloSummary& mc, const std::string& path);

nlohmann::json ControllerJson(const RunResult& result);
nlohmann::json MonteCarloJson(const MonteCarloSummary& mc, std::uint64_t seed);
// The summary of single runs (any subset of the two controllers), in the format every runner uses.
nlohmann::json SummaryJson(const ScenarioConfig& config, const std::vector<RunResult>& results,
                           const std::string& mode);
void WriteJson(const nlohmann::json& j, const std::string& path);

// The sigma table of both controllers, side by side with the paper's.
void PrintSigmaTable(std::ostream& out, const std::vector<RunResult>& results);
// "DIVERGED: proposed left the envelope at t = 0.002 s (|alpha| > 90 deg); ...": said at once
// when a run diverges, and under the sigma table.
std::string DivergenceLine(const RunResult& r);
void PrintMonteCarloTable(std::ostream& out, const MonteCarloSummary& mc);

}  // namespace hgv::bench
