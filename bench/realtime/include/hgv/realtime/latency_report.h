#pragma once
// latency.json, the histogram dump for the PNG script, and the end-of-run table.
// latency.json:
//   { "loop_us": S, "hops": { "<event name>": S, ... },
//     "cycles": releases after grace, "deadline_misses": overruns + missed releases,
//     "deadline_miss_rate": misses / cycles, "overruns": n, "missed_releases": n, "cycles_run": n,
//     "grace": { "cycles_run", "overruns", "missed_releases" },
//     "wake_lateness_us": S, "period_us": p, "steps_seen": n, "steps_with_loop": n,
//     "stale_marks": n, ...extra }
//   with S = { "count", "min", "p50", "p90", "p99", "p99_9", "max", "mean" } in microseconds.
// Every hop of the table is present, with count 0 when nothing measured it.

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "hgv/realtime/latency_histogram.h"
#include "hgv/realtime/latency_recorder.h"
#include "hgv/realtime/periodic_scheduler.h"

namespace hgv::realtime {

struct LoopTiming {
  int64_t period_ns = 0;
  SchedulerStats stats;
  const LatencyHistogram* wake_lateness = nullptr;  // optional
};

nlohmann::json SummaryJsonUs(const LatencyHistogram& h);
// `extra` keys (e.g. "can_backend") are copied to the top level.
nlohmann::json LatencyJson(const LatencyRecorder& recorder, const std::optional<LoopTiming>& timing,
                           const nlohmann::json& extra = nlohmann::json::object());
// Throws std::runtime_error naming the path if it cannot be written.
void WriteJsonFile(const std::string& path, const nlohmann::json& j);

// Non-empty buckets per series: { "loop": [[low_ns, high_ns, count], ...], "hops.<name>": ... }.
nlohmann::json HistogramDump(const LatencyRecorder& recorder);
nlohmann::json HistogramBuckets(const LatencyHistogram& h);

// Fixed-width table: one row per hop and the loop, columns count/min/p50/p90/p99/p99.9/max in
// us, then the deadline line.
void PrintLatencySummary(std::ostream& os, const LatencyRecorder& recorder,
                         const std::optional<LoopTiming>& timing);
void PrintSummaryRow(std::ostream& os, const std::string& name, const LatencyHistogram& h);
void PrintSummaryHeader(std::ostream& os);

}  // namespace hgv::realtime
