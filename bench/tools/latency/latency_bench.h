#pragma once
// hil_latency_bench's work (./bench/hil bench latency): on this machine, in one run, the bare
// Fast DDS ping-pong with the bench's QoS, the bare CAN ping-pong on the bench's CAN backend, and
// the bench's closed loop in real time (hil_launcher on the real-time scenario); prints each
// one's p50 and p99 and the ratio of the loop to the sum of its bare hops (bench_figures.h). The
// pong sides run as separate processes (this program again, --role dds-pong / can-pong).

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_figures.h"
#include "can_ping.h"
#include "dds_ping.h"
#include "hgv/can/can_mapping.h"
#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"

namespace hgv::latency {

struct LatencyBenchOptions {
  std::string self_exe;  // this program, started again for the pong sides
  std::string config_path = "config/paper-realtime.yaml";
  std::string out;  // "" : runs/latency-bench-<time>/
  double loop_seconds = 30.0;
  uint64_t count = 10000;  // timed pings of each bare ping-pong
  bool skip_loop = false;
  // The pong sides (internal): "dds-pong" with `dds`, "can-pong" with `can_spec`.
  std::string role;
  std::string can_spec;
  DdsPingOptions dds;
};

// A pong side: answers until SIGINT/SIGTERM. Returns the exit code.
int RunPongRole(const LatencyBenchOptions& options);

class LatencyBench {
 public:
  explicit LatencyBench(LatencyBenchOptions options) : options_(std::move(options)) {}
  // The three measurements, latency_bench.json and the table. Returns the exit code.
  int Run();

 private:
  void Setup();
  void MeasureDds();
  void MeasureCan();
  void MeasureLoop();
  void PrintFigures() const;

  LatencyBenchOptions options_;
  bench::ScenarioConfig config_;
  bench::BenchConfig bench_;
  can::BusConfig bus_;
  double rate_hz_ = 0.0;
  nlohmann::json result_;
  DdsPingResult dds_;
  realtime::CanPingResult can_;
  Percentiles bare_{};
  Percentiles loop_{};
  Percentiles ratio_{};
  nlohmann::json loop_latency_;  // the loop run's latency.json (null: not run)
};

}  // namespace hgv::latency
