#pragma once
// The latency benchmark's floors besides the bare ping-pongs (latency_bench.h):
// - RunInRealtimeThread: a measurement run in a thread of its own with a participant's real-time
//   set-up (SCHED_FIFO and affinity are per thread, and a thread's policy is inherited by the
//   threads it starts, Fast DDS's included), so the benchmark process itself, and the programs
//   it starts, keep the default scheduler.
// - RunTimerLoop: the bare timer loop, the scheduler alone at the plant's rate and set-up: the
//   machine's own floor for deadline misses.
// - RunCyclonePing: Cyclone DDS's ddsperf ping-pong on the loopback interface only (a DDS floor
//   that is not Fast DDS), when ddsperf is installed.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench_figures.h"
#include "hgv/realtime/host_load.h"
#include "hgv/realtime/latency_histogram.h"
#include "hgv/realtime/periodic_scheduler.h"
#include "hgv/realtime/process_setup.h"

namespace hgv::latency {

template <typename F>
auto RunInRealtimeThread(const realtime::RealtimeOptions& options, realtime::RealtimeReport& report,
                         F work) {
  std::optional<decltype(work())> result;
  std::exception_ptr error;
  std::thread t([&] {
    try {
      report = realtime::ApplyRealtimeOptions(options);
      result.emplace(work());
    } catch (...) {
      error = std::current_exception();
    }
  });
  t.join();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

struct TimerLoopResult {
  realtime::SchedulerStats stats;
  realtime::LatencyHistogram lateness;
  realtime::RealtimeReport setup;
};

// `seconds` after `grace_s` of start-up, at rate_hz, each cycle busy for `busy_us` after its
// wake-up (0: doing nothing).
TimerLoopResult RunTimerLoop(const realtime::RealtimeOptions& options, double rate_hz,
                             double seconds, double grace_s, double busy_us = 0.0);

struct CyclonePingResult {
  bool ran = false;
  std::string why_not;  // when !ran
  // Medians over ddsperf's per-second lines (it prints no whole-run percentiles), round trip.
  double p50_us = 0.0, p99_us = 0.0, max_us = 0.0;
  uint64_t seconds = 0;
};

// ddsperf ping at rate_hz, 48-byte samples (the size of a Measurement), against ddsperf pong,
// both restricted to the loopback interface by a Cyclone config written into work_dir.
CyclonePingResult RunCyclonePing(const std::string& work_dir, double rate_hz, double seconds,
                                 int domain_id);

// p50, p99, p99.9 and max of a histogram, in us.
Percentiles PercentilesUs(const realtime::LatencyHistogram& h);

using realtime::LoadAverage;
using realtime::LoadAverageJson;

}  // namespace hgv::latency
