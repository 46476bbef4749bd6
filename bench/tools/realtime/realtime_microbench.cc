// Cost of the hot-path calls a participant makes every cycle (printed, never asserted).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "hgv/realtime/clock.h"
#include "hgv/realtime/latency_histogram.h"
#include "hgv/realtime/latency_log.h"
#include "hgv/realtime/latency_recorder.h"

namespace {

using hgv::realtime::LatencyEvent;

void BM_HistogramRecord(benchmark::State& state) {
  hgv::realtime::LatencyHistogram h;
  int64_t v = 12345;
  for (auto _ : state) {
    h.Record(v);
    v = (v * 1103515245 + 12345) & 0xFFFFFFF;  // spread over many buckets
  }
  benchmark::DoNotOptimize(h.count());
}
BENCHMARK(BM_HistogramRecord);

void BM_HistogramP99(benchmark::State& state) {
  hgv::realtime::LatencyHistogram h;
  for (int64_t v = 1; v < 1'000'000; v += 7) h.Record(v);
  for (auto _ : state) benchmark::DoNotOptimize(h.ValueAtPercentile(99.0));
}
BENCHMARK(BM_HistogramP99);

void BM_RecorderMarkStep(benchmark::State& state) {
  hgv::realtime::LatencyRecorder r;
  uint64_t step = 0;
  for (auto _ : state) {
    for (int e = 0; e < hgv::realtime::kLatencyEventCount; ++e) {
      r.Mark(step, static_cast<LatencyEvent>(e), static_cast<int64_t>(step * 1000 + e));
    }
    ++step;
  }
  state.SetItemsProcessed(state.iterations() * hgv::realtime::kLatencyEventCount);
}
BENCHMARK(BM_RecorderMarkStep);

void BM_LogWriterMark(benchmark::State& state) {
  const std::string path = "/tmp/hgv_microbench_" + std::to_string(getpid()) + ".lat";
  {
    hgv::realtime::LatencyLogWriter w(path, 0);
    uint32_t step = 0;
    for (auto _ : state) w.Mark(step++, LatencyEvent::kCanCommandSent, 1);
  }
  std::remove(path.c_str());
}
BENCHMARK(BM_LogWriterMark);

void BM_MonotonicNow(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(hgv::realtime::MonotonicNowNs());
}
BENCHMARK(BM_MonotonicNow);

}  // namespace

BENCHMARK_MAIN();
