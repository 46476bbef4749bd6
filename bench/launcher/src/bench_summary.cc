#include "hgv/launcher/bench_summary.h"

#include <algorithm>
#include <cmath>

#include "hgv/config/can_placement.h"
#include "hgv/launcher/host_can.h"
#include "hgv/launcher/host_network.h"
#include "hgv/report/mil_comparison.h"
#include "hgv/report/report.h"
#include "run.h"

namespace hgv::launcher {

namespace {

// Over the session: samples dropped per topic (every participant of every run; the launcher's
// own readers once, their counts span the session) and the name conflicts seen.
nlohmann::json IntegrityTotals(const std::vector<RunStats>& stats) {
  nlohmann::json per_topic = nlohmann::json::object();
  std::uint64_t total = 0;
  nlohmann::json conflicts = nlohmann::json::array();
  const auto add = [&](const nlohmann::json& report) {
    if (!report.is_object()) return;
    const nlohmann::json dropped = report.value("dropped", nlohmann::json::object());
    for (const auto& [topic, t] : dropped.items()) {
      const std::uint64_t n = t.value("dropped", std::uint64_t{0});
      per_topic[topic] = per_topic.value(topic, std::uint64_t{0}) + n;
      total += n;
    }
    for (const auto& c : report.value("name_conflicts", nlohmann::json::array())) {
      conflicts.push_back(c);
    }
  };
  for (std::size_t i = 0; i < stats.size(); ++i) {
    if (!stats[i].integrity.is_object()) continue;
    for (const auto& [name, report] : stats[i].integrity.items()) {
      if (name != "launcher" || i + 1 == stats.size()) add(report);
    }
  }
  return {
      {"dropped_total", total}, {"dropped_per_topic", per_topic}, {"name_conflicts", conflicts}};
}

// Every fault and who asked for it. On the bridge's command path: what the bridge accepted (its
// integrity report: requested by whom, at which step). Otherwise the scenario's faults, applied by
// the plant's actuator model or the servo emulator from the plan, from the time each starts to
// act (`acted`: within the steps the run recorded).
nlohmann::json ScenarioFaults(const config::RunPlan& plan, const RunStats& s) {
  const bench::ScenarioConfig& config = plan.scenario;
  const bench::BenchConfig& bench = plan.bench;
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  const bool own_emulator = bench.participants.servo_emulator == bench::Launch::kLaunch &&
                            bench.can.actuator_command.empty();
  const char* by = !can           ? "plant (actuator model)"
                   : own_emulator ? "servo_emulator (servo model)"
                                  : "external servos (not checked)";
  const double dt_s = config.steps.control_period_s;
  nlohmann::json list = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    const actuator::SurfaceFault& f = config.faults[i];
    if (f.mode == actuator::FaultMode::kNone) continue;
    const double t_s = f.mode == actuator::FaultMode::kGainBias
                           ? std::min(f.gain.t_start_s, f.bias_rad.t_start_s)
                           : f.t_start_s;
    nlohmann::json e;
    e["surface"] = actuator::SurfaceName(i);
    e["mode"] = actuator::FaultModeName(f.mode);
    e["applied_by"] = by;
    e["requested_by"] = "scenario (" + config.source_path + ")";
    e["sim_time_s"] = t_s;
    e["step"] = static_cast<std::uint64_t>(std::max(0.0, std::ceil(t_s / dt_s - 1e-9)));
    e["acted"] = t_s < static_cast<double>(s.steps) * dt_s;
    list.push_back(e);
  }
  return list;
}

nlohmann::json FaultsApplied(const config::RunPlan& plan, const std::vector<RunStats>& stats) {
  const bool bridge_injects = plan.bench.actuator_path == bench::ActuatorPath::kCan &&
                              plan.bench.faults.injection == bench::FaultInjection::kBridge;
  nlohmann::json j = nlohmann::json::object();
  for (const RunStats& s : stats) {
    nlohmann::json list = nlohmann::json::array();
    if (!bridge_injects) {
      list = ScenarioFaults(plan, s);
    } else if (s.integrity.is_object() && s.integrity.contains("bridge") &&
               s.integrity["bridge"].is_object()) {
      for (const auto& f : s.integrity["bridge"].value("faults", nlohmann::json::array())) {
        if (f.value("accepted", false)) list.push_back(f);
      }
    }
    j[bench::ToString(s.controller)] = list;
  }
  return j;
}

}  // namespace

nlohmann::json WriteSummary(const config::RunPlan& plan, const SessionOptions& options,
                            const std::vector<bench::RunResult>& results,
                            const std::vector<RunStats>& stats, double wall_s,
                            const nlohmann::json& clock_offsets, const nlohmann::json& links) {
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
  if (!links.is_null()) j["placement"]["links"] = links;
  // Where the scenario's faults act: the model-in-the-loop comparison applies them in the servo
  // model; the bridge applies the same eq. (14) on the command path (the same positions).
  j["fault_injection"] = can ? bench::ToString(bench.faults.injection) : "plant";
  j["wall_time_s"] = wall_s;
  bool complete = results.size() == config.controllers.size();
  for (const auto& s : stats) {
    nlohmann::json r;
    r["ready_s"] = s.ready_s;
    r["start_attempts"] = s.start_attempts;
    r["stalled_starts"] = s.stalled_starts;
    r["run_s"] = s.run_s;
    r["steps_recorded"] = s.steps;
    r["wall_s_per_step"] = s.steps > 0 ? s.run_s / s.steps : 0.0;
    r["deadline_misses"] = s.deadline_misses;
    r["error"] = s.error.empty() ? nlohmann::json() : nlohmann::json(s.error);
    r["participants_last_detail"] = s.last_detail;
    if (!s.fault_injection.is_null()) r["fault_injection"] = s.fault_injection;
    if (!s.can.is_null()) r["can"] = s.can;
    if (!s.integrity.is_null()) r["integrity"] = s.integrity;
    if (!s.discovery_server.is_null()) r["discovery_server"] = s.discovery_server;
    j["controllers"][bench::ToString(s.controller)]["bench"] = r;
    if (!s.error.empty()) complete = false;
  }
  // Complete means every planned step ran: a diverged or cut-short run never is.
  const std::uint64_t planned = PlannedSteps(config);
  for (const auto& r : results) complete = complete && !r.diverged && r.control_steps == planned;
  j["complete"] = complete;
  j["integrity"] = IntegrityTotals(stats);
  j["integrity"]["faults_applied"] = FaultsApplied(plan, stats);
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
