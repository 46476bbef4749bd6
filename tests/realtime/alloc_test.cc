// The hot paths allocate nothing: global operator new is counted in this binary.

#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "hgv/realtime/latency_histogram.h"
#include "hgv/realtime/latency_log.h"
#include "hgv/realtime/latency_recorder.h"
#include "hgv/realtime/periodic_scheduler.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace hgv::realtime {
namespace {

TEST(NoAllocation, HistogramRecordAndPercentile) {
  LatencyHistogram h;
  const long before = g_allocations;
  for (int64_t v = 0; v < 100000; ++v) h.Record(v * 131);
  volatile int64_t p = h.ValueAtPercentile(99.9);
  (void)p;
  EXPECT_EQ(g_allocations - before, 0);
}

TEST(NoAllocation, RecorderMarkAndClose) {
  LatencyRecorder r(64);
  const long before = g_allocations;
  for (uint64_t s = 0; s < 1000; ++s) {
    for (int e = 0; e < kLatencyEventCount; ++e) {
      r.Mark(s, static_cast<LatencyEvent>(e), static_cast<int64_t>(s * 1000 + e * 10));
    }
  }
  EXPECT_EQ(g_allocations - before, 0);
  EXPECT_GT(r.loop().count(), 0u);
}

TEST(NoAllocation, LogWriterMark) {
  const std::string path = ::testing::TempDir() + "alloc_" + std::to_string(getpid()) + ".bin";
  LatencyLogWriter w(path, 0, 128);
  const long before = g_allocations;
  for (uint32_t s = 0; s < 1000; ++s) w.Mark(s, LatencyEvent::kCanCommandSent, s);  // 7 flushes
  EXPECT_EQ(g_allocations - before, 0);
  w.Close();
  std::remove(path.c_str());
}

TEST(NoAllocation, SchedulerCycle) {
  FakeClock clock;
  PeriodicScheduler s(clock, {1000, 0});
  s.Start();
  const long before = g_allocations;
  for (int i = 0; i < 1000; ++i) {
    s.WaitNextCycle();
    clock.Advance(i % 7 == 0 ? 2500 : 300);
  }
  EXPECT_EQ(g_allocations - before, 0);
  EXPECT_GT(s.stats().missed_releases, 0u);
}

}  // namespace
}  // namespace hgv::realtime
