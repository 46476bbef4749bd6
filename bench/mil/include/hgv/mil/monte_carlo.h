#pragma once
// N paired runs: run i draws its own noise seed and plant dispersions from (seed, i); both
// controllers fly that same draw, so each run is a paired comparison. Runs are spread over worker
// threads; the result does not depend on the thread count.

#include <array>
#include <cstdint>
#include <vector>

#include "hgv/loop/run_metrics.h"
#include "hgv/mil/closed_loop.h"

namespace hgv::bench {

struct MonteCarloRun {
  std::uint64_t noise_seed;
  plant::ModelUncertainty uncertainty;
  RunResult proposed, baseline;  // histories not recorded
};

struct MonteCarloSummary {
  std::vector<MonteCarloRun> runs;
  std::array<Distribution, 3> proposed_sigma, baseline_sigma;
  std::array<double, 3> improvement_median_pct;
  // 95 % percentile-bootstrap interval of the median improvement (kBootstrapResamples resamples,
  // seeded from the Monte Carlo seed: the same seed gives the same interval).
  std::array<Interval, 3> improvement_median_ci_pct;
  std::array<double, 3> improvement_min_pct, improvement_max_pct;
  std::array<double, 3> win_fraction;  // share of runs with proposed sigma < baseline sigma
  int diverged_runs = 0;
};

constexpr int kBootstrapResamples = 2000;
constexpr double kConfidenceLevel = 0.95;

// The draw of run `index` (deterministic in (seed, index)).
MonteCarloRun DrawRun(const MonteCarloConfig& dispersion, std::uint64_t seed, int index);

MonteCarloSummary RunMonteCarlo(const ScenarioConfig& config, int runs, std::uint64_t seed,
                                int threads);

}  // namespace hgv::bench
