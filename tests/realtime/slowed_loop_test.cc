// A deliberately slowed cycle on the real clock: busy work of 3 periods ends at least 3 periods
// after its release, so whatever the machine's load it must show as one overrun and at least two
// skipped releases. Nothing here bounds how fast the machine is.

#include <gtest/gtest.h>

#include "hgv/realtime/clock.h"
#include "hgv/realtime/periodic_scheduler.h"

namespace hgv::realtime {
namespace slowed_loop_test {

TEST(SlowedLoop, EverySlowedCycleShowsAsOverrunAndMissedReleases) {
  constexpr int64_t kPeriod = 1'000'000;
  MonotonicClock clock;
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();
  uint64_t slowed = 0;
  while (s.stats().releases < 200) {
    const Cycle c = s.WaitNextCycle();
    // Mid-block, so that the releases a slowed cycle skips all fall before the 200th.
    if (c.release_index % 20 == 9) {
      ++slowed;
      const int64_t until = c.release_ns + 3 * kPeriod;
      while (clock.NowNs() < until) {
      }
    }
  }
  s.Finish();
  ASSERT_GT(slowed, 0u);
  EXPECT_GE(s.stats().overruns, slowed);
  EXPECT_GE(s.stats().missed_releases, 2 * slowed);
  EXPECT_EQ(s.stats().cycles_run + s.stats().missed_releases, s.stats().releases);
}

}  // namespace slowed_loop_test
}  // namespace hgv::realtime
