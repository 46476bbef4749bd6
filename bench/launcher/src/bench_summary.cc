#include "hgv/launcher/summary_extras.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "hgv/launcher/can_setup.h"
#include "executables.h"
#include "hgv/report/report.h"

namespace hgv::launcher {

nlohmann::json WriteSummary(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                            const SessionOptions& options,
                            const std::vector<bench::RunResult>& results,
                            const std::vector<RunStats>& stats, int domain_id, double wall_s) {
  nlohmann::json j = bench::SummaryJson(config, results, bench.mode);
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  j["transport"] = "dds";
  j["actuator_path"] = bench::ToString(bench.actuator_path);
  const can::BusConfig bus = BridgeBus(bench);
  j["can_interface"] = can ? nlohmann::json(bus.interface) : nlohmann::json();
  j["can_backend"] = can ? nlohmann::json(bus.backend) : nlohmann::json();
  j["environment"] = options.environment;
  j["dds_domain_id"] = domain_id;
  // Where the scenario's faults act: the model-in-the-loop comparison applies them in the servo
  // model; the bridge applies the same eq. (14) on the command path (the same positions).
  j["fault_injection"] = can ? bench::ToString(bench.faults.injection) : "plant";
  j["wall_time_s"] = wall_s;
  bool complete = results.size() == config.controllers.size();
  for (const auto& s : stats) {
    nlohmann::json r;
    r["ready_s"] = s.ready_s;
    r["run_s"] = s.run_s;
    r["steps_recorded"] = s.steps;
    r["wall_s_per_step"] = s.steps > 0 ? s.run_s / s.steps : 0.0;
    r["deadline_misses"] = s.deadline_misses;
    r["error"] = s.error.empty() ? nlohmann::json() : nlohmann::json(s.error);
    r["participants_last_detail"] = s.last_detail;
    if (!s.fault_injection.is_null()) r["fault_injection"] = s.fault_injection;
    j["controllers"][bench::ToString(s.controller)]["bench"] = r;
    if (!s.error.empty()) complete = false;
  }
  j["complete"] = complete;
  for (const auto& r : results) {
    if (r.control_steps == 0)
      j["controllers"][bench::ToString(r.controller)]["sigma_deg"] = nullptr;
  }

  // The same scenario, same seed, by the model-in-the-loop runner: what lockstep must reproduce.
  nlohmann::json mil;
  for (const auto& r : results) {
    if (r.control_steps == 0) continue;
    // A run that ended early is compared over the steps it ran.
    bench::ScenarioConfig same_steps = config;
    same_steps.duration_s = r.control_steps * config.steps.control_period_s;
    bench::RunOptions o = bench::DefaultRunOptions(same_steps, r.controller);
    o.record_history = false;
    const bench::RunResult m = bench::RunClosedLoop(same_steps, o);
    nlohmann::json c;
    c["sigma_deg"] = m.sigma_deg;
    c["compared_steps"] = r.control_steps;
    std::array<double, 3> diff{};
    for (int i = 0; i < 3; ++i)
      diff[i] = 100.0 * (r.sigma_deg[i] - m.sigma_deg[i]) / m.sigma_deg[i];
    c["lockstep_minus_mil_pct"] = diff;
    mil[bench::ToString(r.controller)] = c;
  }
  j["model_in_the_loop"] = mil;
  bench::WriteJson(j, options.out_dir + "/summary.json");
  return j;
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

bool RunPlots(const std::string& out_dir) {
  const std::string cmd = std::string("/usr/bin/python3 ") + kSourceDir +
                          "/bench/report/scripts/plot_run.py '" + out_dir + "' >'" + out_dir +
                          "/logs/plots.log' 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "warning: the figures failed, see " << out_dir << "/logs/plots.log\n";
    return false;
  }
  return true;
}

}  // namespace hgv::launcher
