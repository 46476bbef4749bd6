#include "session_report.h"

#include <iostream>

#include "hgv/can/bus_factory.h"
#include "hgv/launcher/clock_offset.h"
#include "hgv/realtime/host_load.h"
#include "hgv/report/repo_script.h"
#include "hgv/report/report.h"
#include "hgv/report/run_latency.h"
#include "run.h"

namespace hgv::launcher {

void PrintSessionLine(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                      const SessionOptions& options, const can::BusConfig& bus, double wall_s) {
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  std::cout << "scenario " << config.name << " (" << config.source_path << "), "
            << config.duration_s << " s, noise seed " << config.seed << ", " << bench.mode
            << " over DDS"
            << (can ? " and CAN (" + can::DescribeBus(bus) + ")"
                    : std::string(" (actuators in the plant)"))
            << ", " << options.environment << ", " << wall_s << " s wall\n";
}

void PrintSigmas(const bench::ScenarioConfig& config, const std::vector<bench::RunResult>& results,
                 const std::vector<RunStats>& stats) {
  // A run that recorded nothing has no sigma; one that ended early has one over what it ran.
  std::vector<bench::RunResult> recorded;
  for (const bench::RunResult& r : results) {
    if (r.control_steps > 0) recorded.push_back(r);
  }
  if (recorded.empty()) {
    std::cout << "no step was recorded: no sigma table\n";
  } else {
    bench::PrintSigmaTable(std::cout, recorded);
  }
  const std::uint64_t planned = PlannedSteps(config);
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!stats[i].error.empty() && results[i].control_steps > 0) {
      std::cout << "WARNING: the " << bench::ToString(results[i].controller)
                << " run is incomplete: its sigma covers " << results[i].control_steps << " of "
                << planned << " steps\n";
    }
  }
}

void PrintIntegrity(const nlohmann::json& summary) {
  const nlohmann::json& t = summary["integrity"];
  if (t.value("dropped_total", std::uint64_t{0}) == 0 && t["name_conflicts"].empty()) return;
  std::cout << "integrity: " << t["dropped_total"].get<std::uint64_t>()
            << " sample(s) from writers the bench does not expect were dropped (";
  bool first = true;
  for (const auto& [topic, n] : t["dropped_per_topic"].items()) {
    std::cout << (first ? "" : ", ") << topic << " " << n.get<std::uint64_t>();
    first = false;
  }
  std::cout << "); see summary.json \"integrity\"\n";
  for (const auto& c : t["name_conflicts"]) {
    std::cout << "WARNING: participant name conflict: " << c.get<std::string>()
              << " (without DDS-Security the bench cannot tell which is its own)\n";
  }
  std::cout << std::flush;
}

std::string MergeRunLatency(const bench::BenchConfig& bench, const SessionOptions& options,
                            const can::BusConfig& bus, const std::vector<RunStats>& stats,
                            const nlohmann::json& clock_offsets) {
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  const std::map<std::string, std::int64_t> corrections = CorrectionsNs(clock_offsets);
  const auto offset_ns = [&](const std::string& name) -> std::int64_t {
    const bench::HostConfig* h =
        bench.hosts.HostOf(name == "servo" ? std::string("servo_emulator") : name);
    auto it = h ? corrections.find(h->name) : corrections.end();
    return it == corrections.end() ? 0 : it->second;
  };
  std::vector<latency::RunLatencyFiles> files;
  for (const RunStats& s : stats) {
    const std::string tag = bench::ToString(s.controller);
    latency::RunLatencyFiles f{tag, {}, RtStatsPath(options.out_dir, "plant", tag), {}, {}};
    for (const char* name : {"plant", "controller", "bridge", "servo"}) {
      f.logs.push_back(LatencyLogPath(options.out_dir, name, tag));
      f.offsets_ns.push_back(offset_ns(name));
    }
    for (const char* name : {"controller", "bridge", "servo_emulator"}) {
      f.other_stats.push_back(RtStatsPath(options.out_dir, name, tag));
    }
    files.push_back(f);
  }
  latency::RunLatencyOptions lo;
  lo.out_dir = options.out_dir;
  lo.plot = true;
  lo.extra = {{"can_backend", can ? can::DescribeBus(bus) : std::string("none")},
              {"environment", options.environment},
              {"mode", bench.mode},
              {"schedule", bench::ToString(bench.realtime.schedule)},
              {"rate_hz", bench.realtime.plant.rate_hz},
              {"loadavg", realtime::LoadAverageJson()}};
  if (!clock_offsets.is_null()) lo.extra["clock_offsets"] = clock_offsets;
  try {
    latency::WriteRunLatency(files, lo, std::cout);
  } catch (const std::exception& e) {
    std::cerr << "error: latency report: " << e.what() << "\n";
    return e.what();
  }
  return "";
}

void DrawRunFigures(const std::string& out_dir) {
  const report::ScriptRun plot = report::RunRepoScript("bench/report/scripts/plot_run.py",
                                                       {out_dir}, out_dir + "/logs/plots.log");
  if (!plot.ok()) {
    std::cerr << "warning: the figures failed, see " << out_dir << "/logs/plots.log\n";
  }
}

}  // namespace hgv::launcher
