#include "hgv/report/mil_comparison.h"

#include <array>
#include <cstdio>
#include <string>

namespace hgv::report {

nlohmann::json CompareWithMil(const bench::ScenarioConfig& config,
                              const std::vector<bench::RunResult>& results,
                              bench::Schedule schedule) {
  nlohmann::json mil;
  for (const auto& r : results) {
    if (r.control_steps == 0) continue;
    // A run that ended early is compared over the steps it ran.
    bench::ScenarioConfig same_steps = config;
    same_steps.duration_s = r.control_steps * config.steps.control_period_s;
    bench::RunOptions o = bench::DefaultRunOptions(same_steps, r.controller);
    o.record_history = false;
    o.schedule = schedule;
    const bench::RunResult m = bench::RunClosedLoop(same_steps, o);
    nlohmann::json c;
    c["sigma_deg"] = m.sigma_deg;
    c["compared_steps"] = r.control_steps;
    std::array<double, 3> diff{};
    // Equal is 0 % even where both are 0 (a run that diverged at once): 0/0 is not a difference.
    for (int i = 0; i < 3; ++i) {
      diff[i] = r.sigma_deg[i] == m.sigma_deg[i]
                    ? 0.0
                    : 100.0 * (r.sigma_deg[i] - m.sigma_deg[i]) / m.sigma_deg[i];
    }
    c["lockstep_minus_mil_pct"] = diff;
    c["schedule"] = bench::ToString(schedule);
    c["diverged_at_s"] = m.diverged ? nlohmann::json(m.diverged_at_s) : nlohmann::json();
    mil[bench::ToString(r.controller)] = c;
  }
  return mil;
}

void PrintMilComparison(std::ostream& out, const nlohmann::json& summary) {
  if (!summary.contains("model_in_the_loop")) return;
  out << "lockstep vs model-in-the-loop (same seed): sigma difference in %\n";
  for (const auto& [name, c] : summary["model_in_the_loop"].items()) {
    char line[160];
    const auto& d = c["lockstep_minus_mil_pct"];
    std::snprintf(line, sizeof line, "  %-9s  mu %+8.4f %%   alpha %+8.4f %%   beta %+8.4f %%\n",
                  name.c_str(), d[0].get<double>(), d[1].get<double>(), d[2].get<double>());
    out << line;
  }
}

}  // namespace hgv::report
