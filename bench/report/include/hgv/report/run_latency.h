#pragma once
// The launcher's end of a real-time run: merges the per-process latency logs of every controller
// run (one CLOCK_MONOTONIC: the same host, or each host's corrected by its measured offset) with
// the plant's scheduler figures into the run folder's
//   latency.json       loop_us, hops.<name> {count,min,p50,p90,p99,p99_9,max,mean} in us,
//                      cycles, deadline_misses, deadline_miss_rate, ... (latency_report.h),
//                      "runs": the same per controller run, plus `extra` (CAN backend, set-up)
//   latency_hist.json  the histogram buckets, and latency_hist.png drawn from it by
//                      bench/report/scripts/latency_log.py (when python3 and matplotlib run)
// and prints the summary table. The logs stay as they are: the compact per-sample record.

#include <cstdint>

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace hgv::latency {

struct RunLatencyFiles {
  std::string tag;                       // e.g. "proposed"
  std::vector<std::string> logs;         // latency logs of the run (missing files are skipped)
  std::string plant_stats;               // rt_plant_<tag>.json with "scheduler" (may be absent)
  std::vector<std::string> other_stats;  // rt_<participant>_<tag>.json, copied under "participants"
  // Per log (empty: none): its host's clock offset against the launcher's, subtracted from every
  // record of the log (across hosts, bench/launcher's clock_offset.h).
  std::vector<std::int64_t> offsets_ns;
};

struct RunLatencyOptions {
  std::string out_dir;
  bool plot = false;  // draw latency_hist.png (bench/report/scripts/latency_log.py)
  nlohmann::json extra = nlohmann::json::object();
};

// Returns latency.json as written. Throws std::runtime_error naming a file that cannot be read
// (a log that exists but is corrupt) or written.
nlohmann::json WriteRunLatency(const std::vector<RunLatencyFiles>& runs,
                               const RunLatencyOptions& options, std::ostream& summary);

}  // namespace hgv::latency
