// hgv_latency_report LOG... [--json latency.json] [--hist latency_hist.json]
// Merges the per-process latency logs of one run (same host, same CLOCK_MONOTONIC), prints the
// per-hop table and writes latency.json and the histogram dump for scripts/latency_log.py plot.

#include <iostream>
#include <string>
#include <vector>
#include "hgv/cmdline/app.h"

#include "hgv/realtime/latency_log.h"
#include "hgv/realtime/latency_recorder.h"
#include "hgv/realtime/latency_report.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{"Merge latency logs into latency.json and a summary table"};
  std::vector<std::string> logs;
  std::string json_path;
  std::string hist_path;
  app.AddOption("logs", logs, "latency logs (HGVLAT01) of one run").Required();
  app.AddOption("--json", json_path, "write latency.json here");
  app.AddOption("--hist", hist_path, "write the histogram dump here");
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    std::vector<hgv::realtime::LatencyRecord> all;
    for (const std::string& path : logs) {
      std::vector<hgv::realtime::LatencyRecord> r = hgv::realtime::ReadLatencyLog(path);
      all.insert(all.end(), r.begin(), r.end());
    }
    hgv::realtime::LatencyRecorder recorder;
    recorder.AddRecords(std::move(all));
    recorder.Finish();
    hgv::realtime::PrintLatencySummary(std::cout, recorder, std::nullopt);
    if (!json_path.empty()) {
      hgv::realtime::WriteJsonFile(json_path, hgv::realtime::LatencyJson(recorder, std::nullopt));
    }
    if (!hist_path.empty()) {
      hgv::realtime::WriteJsonFile(hist_path, hgv::realtime::HistogramDump(recorder));
    }
  } catch (const std::exception& e) {
    std::cerr << "hgv_latency_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
