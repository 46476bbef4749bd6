// The scheduler's counting, driven by a fake clock: every expected count below follows by hand
// from release k = start + k*period and the scripted work durations.

#include "hgv/realtime/periodic_scheduler.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hgv::realtime {
namespace periodic_scheduler_test {

constexpr int64_t kPeriod = 1000;

TEST(PeriodicScheduler, OnTimeCyclesSleepToEachReleaseAndCountNothing) {
  FakeClock clock(0);
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();
  for (uint64_t k = 0; k < 10; ++k) {
    const Cycle c = s.WaitNextCycle();
    EXPECT_EQ(c.release_index, k);
    EXPECT_EQ(c.release_ns, static_cast<int64_t>(k) * kPeriod);
    EXPECT_EQ(c.wake_ns, c.release_ns);
    EXPECT_EQ(c.missed_before, 0u);
    clock.Advance(300);
  }
  s.Finish();
  EXPECT_EQ(clock.sleeps(), 9);  // release 0 is now: no sleep for it
  EXPECT_EQ(s.stats().cycles_run, 10u);
  EXPECT_EQ(s.stats().releases, 10u);
  EXPECT_EQ(s.stats().overruns, 0u);
  EXPECT_EQ(s.stats().missed_releases, 0u);
  EXPECT_EQ(s.lateness().max_ns(), 0);
}

TEST(PeriodicScheduler, OverrunIntoNextPeriodRunsNextReleaseLateWithoutReanchoring) {
  FakeClock clock(5000);
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();  // release 0 at 5000
  s.WaitNextCycle();
  clock.Advance(1500);  // ends at 6500, after release 1 (6000)
  const Cycle c1 = s.WaitNextCycle();
  EXPECT_EQ(c1.release_index, 1u);
  EXPECT_EQ(c1.wake_ns - c1.release_ns, 500);
  EXPECT_EQ(c1.missed_before, 0u);
  clock.Advance(100);  // ends at 6600, before release 2 (7000)
  const Cycle c2 = s.WaitNextCycle();
  EXPECT_EQ(c2.release_ns, 7000);  // the schedule, not 6500 + period
  EXPECT_EQ(c2.wake_ns, 7000);
  s.Finish();
  EXPECT_EQ(s.stats().overruns, 1u);
  EXPECT_EQ(s.stats().missed_releases, 0u);
  EXPECT_EQ(s.stats().deadline_misses(), 1u);
  EXPECT_EQ(s.lateness().max_ns(), 500);
  EXPECT_EQ(s.lateness().count(), 3u);
}

TEST(PeriodicScheduler, WorkEndingExactlyAtNextReleaseIsNotAnOverrun) {
  FakeClock clock(0);
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();
  s.WaitNextCycle();
  clock.Advance(kPeriod);  // done at 1000 = release 1: the deadline is met
  const Cycle c = s.WaitNextCycle();
  EXPECT_EQ(c.release_index, 1u);
  EXPECT_EQ(c.wake_ns, 1000);
  s.Finish();
  EXPECT_EQ(s.stats().overruns, 0u);
}

TEST(PeriodicScheduler, EndCycleClosesTheCycleSoThatWaitingAfterItIsNotAnOverrun) {
  FakeClock clock(0);
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();
  s.WaitNextCycle();
  clock.Advance(400);  // the work of release 0 ends at 400
  s.EndCycle();
  clock.Advance(700);  // then idle (waiting for a sample) until 1100, after release 1
  const Cycle c1 = s.WaitNextCycle();
  EXPECT_EQ(c1.release_index, 1u);
  EXPECT_EQ(c1.wake_ns, 1100);
  clock.Advance(1000);  // release 1's work, not ended early: ends at 2100, after release 2
  s.WaitNextCycle();
  s.EndCycle();
  s.EndCycle();  // nothing open: no-op
  s.Finish();
  EXPECT_EQ(s.stats().overruns, 1u);  // release 1's only
  EXPECT_EQ(s.stats().missed_releases, 0u);
}

TEST(PeriodicScheduler, StallSkipsReleasesAndCountsEachAgainstTheSchedule) {
  FakeClock clock(0);
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();
  s.WaitNextCycle();
  clock.Advance(3500);  // ends at 3500: releases 1 and 2 passed unserved, 3 passed at 3000
  const Cycle c = s.WaitNextCycle();
  EXPECT_EQ(c.release_index, 3u);
  EXPECT_EQ(c.missed_before, 2u);
  EXPECT_EQ(c.wake_ns - c.release_ns, 500);
  clock.Advance(10);
  const Cycle next = s.WaitNextCycle();
  EXPECT_EQ(next.release_index, 4u);
  EXPECT_EQ(next.release_ns, 4000);
  s.Finish();
  EXPECT_EQ(s.stats().overruns, 1u);         // cycle 0
  EXPECT_EQ(s.stats().missed_releases, 2u);  // releases 1, 2
  EXPECT_EQ(s.stats().cycles_run, 3u);       // releases 0, 3, 4
  EXPECT_EQ(s.stats().releases, 5u);         // 0..4
  EXPECT_EQ(s.stats().deadline_misses(), 3u);
  EXPECT_DOUBLE_EQ(s.stats().deadline_miss_rate(), 3.0 / 5.0);  // per release, grace excluded
}

TEST(PeriodicScheduler, MissRateBeforeAnyReleaseIsZero) {
  EXPECT_EQ(SchedulerStats{}.deadline_miss_rate(), 0.0);
}

TEST(PeriodicScheduler, LongStallIsCountedWithoutIteratingEachRelease) {
  FakeClock clock(0);
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();
  s.WaitNextCycle();
  clock.Advance(1'000'000'000);  // 1 s at a 1 us period: releases 1..999999 skipped
  const Cycle c = s.WaitNextCycle();
  EXPECT_EQ(c.release_index, 1'000'000u);
  EXPECT_EQ(s.stats().missed_releases, 999'999u);
}

TEST(PeriodicScheduler, GracePeriodMissesAreReportedApart) {
  // grace 2500 ns: releases 0, 1, 2 (at 0, 1000, 2000) are start-up.
  FakeClock clock(0);
  PeriodicScheduler s(clock, {kPeriod, 2500});
  s.Start();
  s.WaitNextCycle();  // release 0
  clock.Advance(100);
  const Cycle c1 = s.WaitNextCycle();  // release 1 at 1000
  EXPECT_TRUE(c1.in_grace);
  clock.Advance(2100);  // ends 3100: overrun of 1 (grace), release 2 skipped (grace)
  const Cycle c3 = s.WaitNextCycle();
  EXPECT_EQ(c3.release_index, 3u);
  EXPECT_FALSE(c3.in_grace);
  clock.Advance(2000);  // ends 5100: overrun of 3, release 4 skipped, 5 served
  const Cycle c5 = s.WaitNextCycle();
  EXPECT_EQ(c5.release_index, 5u);
  clock.Advance(100);
  s.Finish();
  const SchedulerStats& st = s.stats();
  EXPECT_EQ(st.grace_cycles_run, 2u);
  EXPECT_EQ(st.grace_overruns, 1u);
  EXPECT_EQ(st.grace_missed_releases, 1u);
  EXPECT_EQ(st.cycles_run, 2u);  // releases 3, 5
  EXPECT_EQ(st.overruns, 1u);
  EXPECT_EQ(st.missed_releases, 1u);  // release 4
  EXPECT_EQ(st.releases, 3u);         // 3, 4, 5
  EXPECT_EQ(st.deadline_misses(), 2u);
  EXPECT_EQ(s.lateness().count(), 2u);  // grace cycles are not in the lateness figures
}

TEST(PeriodicScheduler, FinishCountsTheLastCyclesOverrun) {
  FakeClock clock(0);
  PeriodicScheduler s(clock, {kPeriod, 0});
  s.Start();
  s.WaitNextCycle();
  clock.Advance(1200);
  s.Finish();
  EXPECT_EQ(s.stats().overruns, 1u);
  s.Finish();  // a second Finish has no open cycle to count
  EXPECT_EQ(s.stats().overruns, 1u);
}

TEST(PeriodicScheduler, RejectsBadConfigAndUseBeforeStart) {
  FakeClock clock;
  EXPECT_THROW(PeriodicScheduler(clock, {0, 0}), std::invalid_argument);
  EXPECT_THROW(PeriodicScheduler(clock, {1000, -1}), std::invalid_argument);
  PeriodicScheduler s(clock, {1000, 0});
  EXPECT_THROW(s.WaitNextCycle(), std::logic_error);
}

TEST(MonotonicClock, SleepUntilReturnsNoEarlierThanTheDeadline) {
  MonotonicClock clock;
  const int64_t deadline = clock.NowNs() + 2'000'000;
  clock.SleepUntilNs(deadline);
  EXPECT_GE(clock.NowNs(), deadline);
}

TEST(PeriodicScheduler, RealClockRunAccountsForEveryRelease) {
  // No timing assertion: whatever the load, every release is either run or counted missed.
  MonotonicClock clock;
  PeriodicScheduler s(clock, {1'000'000, 0});
  s.Start();
  Cycle last;
  for (int i = 0; i < 20; ++i) last = s.WaitNextCycle();
  s.Finish();
  EXPECT_EQ(s.stats().cycles_run + s.stats().missed_releases, s.stats().releases);
  EXPECT_EQ(s.stats().releases, last.release_index + 1);
  EXPECT_GE(s.lateness().min_ns(), 0);
}

}  // namespace periodic_scheduler_test
}  // namespace hgv::realtime
