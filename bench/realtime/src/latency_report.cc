#include "hgv/realtime/latency_report.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "hgv/realtime/atomic_file.h"

namespace hgv::realtime {
namespace {

double Us(int64_t ns) {
  return static_cast<double>(ns) / 1000.0;
}

}  // namespace

nlohmann::json SummaryJsonUs(const LatencyHistogram& h) {
  const LatencySummary s = h.Summary();
  nlohmann::json j;
  j["count"] = s.count;
  j["min"] = Us(s.min_ns);
  j["p50"] = Us(s.p50_ns);
  j["p90"] = Us(s.p90_ns);
  j["p99"] = Us(s.p99_ns);
  j["p99_9"] = Us(s.p99_9_ns);
  j["max"] = Us(s.max_ns);
  j["mean"] = s.mean_ns / 1000.0;
  if (h.negative_count() > 0) j["negative_samples"] = h.negative_count();
  return j;
}

nlohmann::json LatencyJson(const LatencyRecorder& recorder, const std::optional<LoopTiming>& timing,
                           const nlohmann::json& extra) {
  nlohmann::json j;
  j["loop_us"] = SummaryJsonUs(recorder.loop());
  nlohmann::json hops = nlohmann::json::object();
  for (int e = 1; e < kLatencyEventCount; ++e) {
    const LatencyEvent ev = static_cast<LatencyEvent>(e);
    hops[std::string(EventName(ev))] = SummaryJsonUs(recorder.hop(ev));
  }
  j["hops"] = hops;
  j["steps_seen"] = recorder.steps_seen();
  j["steps_with_loop"] = recorder.steps_completed();
  j["stale_marks"] = recorder.stale_marks();
  if (timing) {
    const SchedulerStats& s = timing->stats;
    j["period_us"] = Us(timing->period_ns);
    j["cycles"] = s.releases;
    j["cycles_run"] = s.cycles_run;
    j["deadline_misses"] = s.deadline_misses();
    j["deadline_miss_rate"] = s.deadline_miss_rate();
    j["overruns"] = s.overruns;
    j["missed_releases"] = s.missed_releases;
    j["grace"] = {{"cycles_run", s.grace_cycles_run},
                  {"overruns", s.grace_overruns},
                  {"missed_releases", s.grace_missed_releases}};
    if (timing->wake_lateness) j["wake_lateness_us"] = SummaryJsonUs(*timing->wake_lateness);
  }
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

void WriteJsonFile(const std::string& path, const nlohmann::json& j) {
  // Strings that are not UTF-8 are replaced (U+FFFD), not thrown about after the run: the record
  // is kept whatever a name holds.
  WriteFileAtomically(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

nlohmann::json HistogramBuckets(const LatencyHistogram& h) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < LatencyHistogram::BucketCount(); ++i) {
    if (h.CountAt(i) == 0) continue;
    rows.push_back({LatencyHistogram::BucketLow(i), LatencyHistogram::BucketHigh(i), h.CountAt(i)});
  }
  return rows;
}

nlohmann::json HistogramDump(const LatencyRecorder& recorder) {
  nlohmann::json j;
  j["loop"] = HistogramBuckets(recorder.loop());
  for (int e = 1; e < kLatencyEventCount; ++e) {
    const LatencyEvent ev = static_cast<LatencyEvent>(e);
    if (recorder.hop(ev).count() == 0) continue;
    j["hops." + std::string(EventName(ev))] = HistogramBuckets(recorder.hop(ev));
  }
  return j;
}

void PrintSummaryHeader(std::ostream& os) {
  char line[160];
  std::snprintf(line, sizeof line, "%-34s %9s %9s %9s %9s %9s %9s %9s\n", "latency [us]", "count",
                "min", "p50", "p90", "p99", "p99.9", "max");
  os << line;
}

void PrintSummaryRow(std::ostream& os, const std::string& name, const LatencyHistogram& h) {
  const LatencySummary s = h.Summary();
  char line[200];
  std::snprintf(line, sizeof line, "%-34s %9llu %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f\n",
                name.c_str(), static_cast<unsigned long long>(s.count), Us(s.min_ns), Us(s.p50_ns),
                Us(s.p90_ns), Us(s.p99_ns), Us(s.p99_9_ns), Us(s.max_ns));
  os << line;
}

void PrintLatencySummary(std::ostream& os, const LatencyRecorder& recorder,
                         const std::optional<LoopTiming>& timing) {
  PrintSummaryHeader(os);
  for (int e = 1; e < kLatencyEventCount; ++e) {
    const LatencyEvent ev = static_cast<LatencyEvent>(e);
    PrintSummaryRow(os, std::string(EventName(ev)), recorder.hop(ev));
  }
  PrintSummaryRow(os, "loop (measurements -> feedback)", recorder.loop());
  if (timing) {
    const SchedulerStats& s = timing->stats;
    char line[240];
    std::snprintf(line, sizeof line,
                  "cycles %llu at %.1f us: deadline misses %llu (%.4f %%: %llu overruns, %llu "
                  "missed releases); grace period: %llu overruns, %llu missed\n",
                  static_cast<unsigned long long>(s.releases), Us(timing->period_ns),
                  static_cast<unsigned long long>(s.deadline_misses()),
                  s.releases ? 100.0 * static_cast<double>(s.deadline_misses()) /
                                   static_cast<double>(s.releases)
                             : 0.0,
                  static_cast<unsigned long long>(s.overruns),
                  static_cast<unsigned long long>(s.missed_releases),
                  static_cast<unsigned long long>(s.grace_overruns),
                  static_cast<unsigned long long>(s.grace_missed_releases));
    os << line;
  }
}

}  // namespace hgv::realtime
