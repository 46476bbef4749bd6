#include "hgv/mil/monte_carlo.h"

#include <algorithm>
#include <atomic>
#include <random>
#include <thread>

namespace hgv::bench {

namespace {

// SplitMix64: decorrelates the per-run seeds derived from (seed, index).
std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

MonteCarloRun DrawRun(const MonteCarloConfig& d, std::uint64_t seed, int index) {
  MonteCarloRun run;
  run.noise_seed = SplitMix64(seed * 1000003ULL + static_cast<std::uint64_t>(index));
  std::mt19937_64 rng(SplitMix64(run.noise_seed ^ 0xd1b54a32d192ed03ULL));
  auto draw = [&rng](const DispersionRange& r) {
    return std::uniform_real_distribution<double>(r.min, r.max)(rng);
  };
  plant::ModelUncertainty& u = run.uncertainty;
  u.Cl_factor = draw(d.Cl);
  u.Cm_factor = draw(d.Cm);
  u.Cn_factor = draw(d.Cn);
  u.Ixx_factor = draw(d.Ixx);
  u.Iyy_factor = draw(d.Iyy);
  u.Izz_factor = draw(d.Izz);
  u.mass_factor = draw(d.mass);
  return run;
}

MonteCarloSummary RunMonteCarlo(const ScenarioConfig& config, int runs, std::uint64_t seed,
                                int threads) {
  MonteCarloSummary mc;
  mc.runs.resize(runs);
  for (int i = 0; i < runs; ++i) mc.runs[i] = DrawRun(config.monte_carlo, seed, i);

  std::atomic<int> next{0};
  auto worker = [&]() {
    for (int i = next++; i < runs; i = next++) {
      MonteCarloRun& run = mc.runs[i];
      for (ControllerKind kind : {ControllerKind::kProposed, ControllerKind::kBaseline}) {
        RunOptions o;
        o.controller = kind;
        o.noise_seed = run.noise_seed;
        o.uncertainty = run.uncertainty;
        o.record_history = false;
        (kind == ControllerKind::kProposed ? run.proposed : run.baseline) =
            RunClosedLoop(config, o);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  for (int ch = 0; ch < 3; ++ch) {
    std::vector<double> p, b, imp;
    int wins = 0;
    for (const auto& run : mc.runs) {
      p.push_back(run.proposed.sigma_deg[ch]);
      b.push_back(run.baseline.sigma_deg[ch]);
      imp.push_back(ImprovementPct(run.proposed.sigma_deg, run.baseline.sigma_deg)[ch]);
      // A diverged run is a loss for whoever diverged, whatever its truncated sigma says.
      const bool proposed_ok = !run.proposed.diverged;
      if (proposed_ok &&
          (run.baseline.diverged || run.proposed.sigma_deg[ch] < run.baseline.sigma_deg[ch])) {
        ++wins;
      }
    }
    mc.proposed_sigma[ch] = Describe(p);
    mc.baseline_sigma[ch] = Describe(b);
    mc.improvement_median_pct[ch] = Percentile(imp, 0.5);
    mc.improvement_median_ci_pct[ch] = BootstrapMedianCi(imp, kConfidenceLevel, kBootstrapResamples,
                                                         SplitMix64(seed ^ (0xb0075ULL + ch)));
    mc.improvement_min_pct[ch] = *std::min_element(imp.begin(), imp.end());
    mc.improvement_max_pct[ch] = *std::max_element(imp.begin(), imp.end());
    mc.win_fraction[ch] = runs > 0 ? static_cast<double>(wins) / runs : 0.0;
  }
  for (const auto& run : mc.runs) {
    if (run.proposed.diverged || run.baseline.diverged) ++mc.diverged_runs;
  }
  return mc;
}

}  // namespace hgv::bench
