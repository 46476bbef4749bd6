#include "hgv/launcher/bench_summary.h"

#include "hgv/config/can_placement.h"
#include "hgv/launcher/host_can.h"
#include "hgv/launcher/host_network.h"
#include "hgv/report/mil_comparison.h"
#include "hgv/report/report.h"
#include "run.h"

namespace hgv::launcher {

nlohmann::json WriteSummary(const config::RunPlan& plan, const SessionOptions& options,
                            const std::vector<bench::RunResult>& results,
                            const std::vector<RunStats>& stats, double wall_s,
                            const nlohmann::json& clock_offsets) {
  const bench::ScenarioConfig& config = plan.scenario;
  const bench::BenchConfig& bench = plan.bench;
  nlohmann::json j = bench::SummaryJson(config, results, bench.mode);
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  j["transport"] = "dds";
  j["actuator_path"] = bench::ToString(bench.actuator_path);
  // The interface the servos are on (in split placement the guest's vcan; the bridge's own link
  // is can_backend + can_link).
  const can::BusConfig& bus = plan.mapping.bus;
  j["can_interface"] = can ? nlohmann::json(config::CanSideBus(plan).interface) : nlohmann::json();
  j["can_backend"] = can ? nlohmann::json(bus.backend) : nlohmann::json();
  j["can_link"] = can ? nlohmann::json(bus.interface) : nlohmann::json();
  j["can_path"] = DescribeCanPath(plan);
  j["environment"] = options.environment;
  if (!options.network_namespace.empty()) j["network_namespace"] = options.network_namespace;
  j["dds_domain_id"] = bench.dds.domain_id;
  j["placement"] = PlacementSummary(bench);
  if (!clock_offsets.is_null()) j["placement"]["clock_offsets"] = clock_offsets;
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
    if (!s.can.is_null()) r["can"] = s.can;
    if (!s.discovery_server.is_null()) r["discovery_server"] = s.discovery_server;
    j["controllers"][bench::ToString(s.controller)]["bench"] = r;
    if (!s.error.empty()) complete = false;
  }
  // Complete means every planned step ran: a diverged or cut-short run never is.
  const std::uint64_t planned = PlannedSteps(config);
  for (const auto& r : results) complete = complete && !r.diverged && r.control_steps == planned;
  j["complete"] = complete;
  j["planned_steps"] = planned;
  for (const auto& r : results) {
    if (r.control_steps == 0)
      j["controllers"][bench::ToString(r.controller)]["sigma_deg"] = nullptr;
  }

  // The same scenario, same seed, by the model-in-the-loop runner: what lockstep must reproduce
  // (with the plant's one-step delay on the pipelined schedule).
  j["schedule"] = bench::ToString(bench.realtime.schedule);
  j["model_in_the_loop"] = report::CompareWithMil(config, results, bench.realtime.schedule);
  bench::WriteJson(j, options.out_dir + "/summary.json");
  return j;
}

}  // namespace hgv::launcher
