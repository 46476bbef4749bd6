#include "hgv/report/run_latency.h"

#include <filesystem>
#include <fstream>
#include <optional>

#include "hgv/realtime/latency_log.h"
#include "hgv/realtime/latency_recorder.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/rt_stats.h"
#include "hgv/report/repo_script.h"

namespace hgv::latency {

namespace fs = std::filesystem;
using realtime::LatencyHistogram;
using realtime::LatencyRecorder;
using realtime::LoopTiming;
using realtime::SchedulerStats;

namespace {

std::optional<nlohmann::json> ReadJson(const std::string& path) {
  if (path.empty() || !fs::exists(path)) return std::nullopt;
  std::ifstream f(path);
  try {
    return nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void Add(SchedulerStats& total, const SchedulerStats& s) {
  total.releases += s.releases;
  total.cycles_run += s.cycles_run;
  total.overruns += s.overruns;
  total.missed_releases += s.missed_releases;
  total.grace_cycles_run += s.grace_cycles_run;
  total.grace_overruns += s.grace_overruns;
  total.grace_missed_releases += s.grace_missed_releases;
}

// Every record of the run's logs, each log's host clock offset taken out.
std::vector<realtime::LatencyRecord> ReadLogs(const RunLatencyFiles& run) {
  std::vector<realtime::LatencyRecord> records;
  for (std::size_t i = 0; i < run.logs.size(); ++i) {
    const std::string& log = run.logs[i];
    if (!fs::exists(log)) continue;
    std::vector<realtime::LatencyRecord> r = realtime::ReadLatencyLog(log);
    const std::int64_t offset_ns = i < run.offsets_ns.size() ? run.offsets_ns[i] : 0;
    for (realtime::LatencyRecord& record : r) record.t_ns -= offset_ns;
    records.insert(records.end(), r.begin(), r.end());
  }
  return records;
}

}  // namespace

nlohmann::json WriteRunLatency(const std::vector<RunLatencyFiles>& runs,
                               const RunLatencyOptions& options, std::ostream& summary) {
  LatencyRecorder all;
  SchedulerStats total;
  LatencyHistogram lateness;
  int64_t period_ns = 0;
  bool have_timing = false;
  nlohmann::json per_run = nlohmann::json::object();
  nlohmann::json last_setup = nlohmann::json::object();
  for (const RunLatencyFiles& run : runs) {
    // One recorder per run: steps restart at 0 in each.
    LatencyRecorder rec;
    rec.AddRecords(ReadLogs(run));
    rec.Finish();
    std::optional<LoopTiming> timing;
    LatencyHistogram run_lateness;
    const std::optional<nlohmann::json> plant = ReadJson(run.plant_stats);
    nlohmann::json run_extra = nlohmann::json::object();
    if (plant && plant->contains("scheduler")) {
      const nlohmann::json& s = plant->at("scheduler");
      timing = LoopTiming{s.at("period_ns").get<int64_t>(), SchedulerStatsFromJson(s), nullptr};
      run_lateness = HistogramFromBuckets(s.at("wake_lateness_buckets"));
      timing->wake_lateness = &run_lateness;
      period_ns = timing->period_ns;
      have_timing = true;
      Add(total, timing->stats);
      lateness.Merge(run_lateness);
      run_extra["plant"] = *plant;
      run_extra["plant"]["scheduler"].erase("wake_lateness_buckets");
    }
    for (const std::string& path : run.other_stats) {
      if (auto j = ReadJson(path)) {
        run_extra[j->value("participant", fs::path(path).stem().string())] = *j;
      }
    }
    nlohmann::json j = realtime::LatencyJson(rec, timing);
    j["participants"] = run_extra;
    // What each participant's real-time set-up actually got (refusals included), in one place.
    nlohmann::json setup = nlohmann::json::object();
    for (const auto& [who, stats] : run_extra.items()) {
      if (stats.contains("setup")) setup[who] = stats["setup"].value("summary", "");
    }
    j["realtime_setup"] = setup;
    last_setup = setup;
    per_run[run.tag] = j;
    realtime::WriteJsonFile(options.out_dir + "/latency_" + run.tag + ".json", j);
    all.Merge(rec);
  }
  std::optional<LoopTiming> timing;
  if (have_timing) timing = LoopTiming{period_ns, total, &lateness};
  nlohmann::json extra = options.extra;
  extra["runs"] = per_run;
  extra["realtime_setup"] = last_setup;
  const nlohmann::json latency = realtime::LatencyJson(all, timing, extra);
  realtime::WriteJsonFile(options.out_dir + "/latency.json", latency);
  const std::string hist = options.out_dir + "/latency_hist.json";
  realtime::WriteJsonFile(hist, realtime::HistogramDump(all));

  summary << "latency (" << runs.size() << " run" << (runs.size() == 1 ? "" : "s")
          << (options.extra.contains("clock_offsets")
                  ? ", each host's CLOCK_MONOTONIC corrected by its measured offset):\n"
                  : ", CLOCK_MONOTONIC on this host):\n");
  realtime::PrintLatencySummary(summary, all, timing);
  if (options.plot && all.loop().count() > 0) {
    const std::string png = options.out_dir + "/latency_hist.png";
    const report::ScriptRun plot = report::RunRepoScript(
        "bench/report/scripts/latency_log.py", {"plot", "--hist", hist, "--out", png}, "/dev/null");
    if (!plot.ok() || !fs::exists(png)) {
      summary << "warning: the latency histogram PNG was not drawn (" << plot.command << ")\n";
    }
  }
  return latency;
}

}  // namespace hgv::latency
