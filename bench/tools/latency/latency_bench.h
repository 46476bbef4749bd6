#pragma once
// hil_latency_bench's work (./bench/hil bench latency): on this machine, in one run,
//  1. the bare timer loop (the scheduler alone, the plant's real-time set-up): the floor for
//  misses;
//  2. the DDS ping-pongs of dds_variants.h: the minimal WaitSet ping-pong on the loop topics'
//     profiles (the bare DDS), the bench's own endpoints, and the alternative deliveries;
//  3. Cyclone DDS's ddsperf round trip on the loopback interface (when installed);
//  4. the bare CAN ping-pong on the bench's CAN backend;
//  5. the bench's closed loop in real time (hil_launcher), once per schedule (chain, pipelined);
//  6. after the chain, the bare timer loop again, each cycle busy for the chain's median loop:
//     the floor for misses of any loop that keeps its period that long on this machine (stalls
//     of the virtual machine longer than the period's remainder become overruns);
// then prints p50/p99/p99.9/max of each, every hop against half the minimal round trip, the
// loop against the bare loop (bench_figures.h), misses split into overruns and missed releases,
// the real-time set-up in force and the load average, and writes <out>/latency_bench.json.
// Every measuring side runs with the real-time set-up of the participant it stands for (the ping
// and the timer loop as the plant, the DDS pong as the controller, the CAN ping as the bridge,
// the CAN pong as the servo emulator). The pong sides run as separate processes (this program
// again, --role dds-pong / can-pong).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_figures.h"
#include "bench_probes.h"
#include "can_ping.h"
#include "dds_ping.h"
#include "dds_variants.h"
#include "hgv/can/can_mapping.h"
#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"

namespace hgv::latency {

struct LatencyBenchOptions {
  std::string self_exe;  // this program, started again for the pong sides
  std::string config_path = "config/paper-realtime.yaml";
  std::string out;             // "" : runs/latency-bench-<time>/
  double loop_seconds = 30.0;  // each closed loop and the bare timer loop
  uint64_t count = 10000;      // timed pings of each bare ping-pong
  bool skip_loop = false;
  bool alternatives = true;  // the alt_* DDS deliveries too
  std::vector<std::string> schedules{"chain", "pipelined"};
  // The pong sides (internal): "dds-pong" with `dds`, "can-pong" with `can_spec`; `rt` their
  // real-time set-up.
  std::string role;
  std::string can_spec;
  DdsPingOptions dds;
  realtime::RealtimeOptions rt;
};

// A pong side: answers until SIGINT/SIGTERM. Returns the exit code.
int RunPongRole(const LatencyBenchOptions& options);

class LatencyBench {
 public:
  explicit LatencyBench(LatencyBenchOptions options) : options_(std::move(options)) {}
  // The measurements, latency_bench.json and the table. Returns the exit code.
  int Run();

 private:
  void Setup();
  // The bare timer loop into `into`, result_[key]; busy_us of busy work per cycle.
  void MeasureTimerLoop(const std::string& key, double busy_us, TimerLoopResult& into);
  bool PrepareSecurity();
  void MeasureDds();
  DdsPingResult MeasureDdsVariant(const DdsVariant& variant, int index);
  void MeasureCyclone();
  void MeasureCan();
  void MeasureLoop(const std::string& schedule);
  void PrintFigures() const;
  void PrintLoop(const std::string& schedule, const nlohmann::json& loop) const;
  realtime::RealtimeOptions RtOf(const bench::RealtimeParticipantConfig& p) const;

  LatencyBenchOptions options_;
  bench::ScenarioConfig config_;
  bench::BenchConfig bench_;
  can::BusConfig bus_;
  double rate_hz_ = 0.0;
  nlohmann::json result_;
  std::vector<DdsVariant> variants_;
  std::map<std::string, Percentiles> dds_rtt_;  // by variant key
  Percentiles minimal_rtt_{};
  TimerLoopResult timer_;
  TimerLoopResult busy_timer_;  // when measured (after the chain): busy for its median loop
  double busy_us_ = 0.0;
  CyclonePingResult cyclone_;
  realtime::CanPingResult can_;
  Percentiles bare_{};
  std::map<std::string, nlohmann::json> loops_;  // by schedule: result_["loops"][schedule]
};

}  // namespace hgv::latency
