// Hop and loop durations from event marks with hand-chosen timestamps.

#include "hgv/realtime/latency_recorder.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hgv::realtime {
namespace latency_recorder_test {

using E = LatencyEvent;

// Step s: event i at 1 ms * s + 5*i*(i+1) ns, so the hop ending at event i lasts 10*i ns and the
// loop (event 1 -> 10) lasts 550 - 10 = 540 ns.
int64_t Stamp(uint64_t step, int event) {
  return 1'000'000 * static_cast<int64_t>(step) + 10 * event * (event + 1) / 2;
}

void MarkAll(LatencyRecorder& r, uint64_t step) {
  for (int e = 0; e < kLatencyEventCount; ++e) r.Mark(step, static_cast<E>(e), Stamp(step, e));
}

TEST(LatencyEvents, TableIsInOrderWithUniqueNames) {
  for (int i = 0; i < kLatencyEventCount; ++i) {
    EXPECT_EQ(EventIndex(kLatencyEvents[static_cast<size_t>(i)].event), i);
    EXPECT_EQ(EventFromName(kLatencyEvents[static_cast<size_t>(i)].name),
              kLatencyEvents[static_cast<size_t>(i)].event);
  }
  EXPECT_EQ(EventName(E::kControllerReceivesMeasurements), "controller_receives_measurements");
  EXPECT_FALSE(EventFromName("no_such_hop").has_value());
  EXPECT_FALSE(EventFromIndex(kLatencyEventCount).has_value());
}

TEST(LatencyRecorder, EachHopIsTheGapToThePreviousEvent) {
  LatencyRecorder r;
  for (uint64_t s = 0; s < 100; ++s) MarkAll(r, s);
  r.Finish();
  EXPECT_EQ(r.steps_seen(), 100u);
  EXPECT_EQ(r.steps_completed(), 100u);
  EXPECT_EQ(r.hop(E::kPlantCycleRelease).count(), 0u);
  for (int e = 1; e < kLatencyEventCount; ++e) {
    const LatencyHistogram& h = r.hop(static_cast<E>(e));
    EXPECT_EQ(h.count(), 100u) << e;
    EXPECT_EQ(h.min_ns(), 10 * e) << e;
    EXPECT_EQ(h.max_ns(), 10 * e) << e;
  }
  EXPECT_EQ(r.loop().min_ns(), 540);
  EXPECT_EQ(r.loop().max_ns(), 540);
}

TEST(LatencyRecorder, MarksInAnyOrderAndRepeatsReplace) {
  LatencyRecorder r;
  r.Mark(7, E::kPlantReceivesFeedback, 9000);
  r.Mark(7, E::kBridgePublishesFeedback, 8000);
  r.Mark(7, E::kPlantPublishesMeasurements, 1000);
  r.Mark(7, E::kBridgePublishesFeedback, 8500);  // replaces 8000
  r.Finish();
  EXPECT_EQ(r.hop(E::kPlantReceivesFeedback).min_ns(), 500);
  EXPECT_EQ(r.loop().min_ns(), 8000);
  // Hops whose earlier event is missing are not counted.
  EXPECT_EQ(r.hop(E::kBridgePublishesFeedback).count(), 0u);
  EXPECT_EQ(r.hop(E::kControllerReceivesMeasurements).count(), 0u);
}

TEST(LatencyRecorder, StepWithoutBothLoopEndsHasNoLoopSample) {
  LatencyRecorder r;
  r.Mark(1, E::kPlantPublishesMeasurements, 100);
  r.Mark(1, E::kControllerReceivesMeasurements, 250);
  r.Finish();
  EXPECT_EQ(r.loop().count(), 0u);
  EXPECT_EQ(r.steps_completed(), 0u);
  EXPECT_EQ(r.hop(E::kControllerReceivesMeasurements).min_ns(), 150);
}

TEST(LatencyRecorder, RingReuseClosesOldStepAndCountsStaleMarks) {
  LatencyRecorder r(4);
  r.Mark(0, E::kPlantPublishesMeasurements, 0);
  r.Mark(0, E::kPlantReceivesFeedback, 700);
  r.Mark(4, E::kPlantPublishesMeasurements, 4000);  // same slot: step 0 is closed now
  EXPECT_EQ(r.loop().count(), 1u);
  EXPECT_EQ(r.loop().min_ns(), 700);
  r.Mark(0, E::kControllerReceivesMeasurements, 100);  // too late for step 0
  EXPECT_EQ(r.stale_marks(), 1u);
  r.Finish();
  EXPECT_EQ(r.steps_seen(), 2u);
}

TEST(LatencyRecorder, OfflineRecordsFromSeveralLogsGiveTheLiveResult) {
  LatencyRecorder live;
  std::vector<LatencyRecord> plant, controller;
  for (uint32_t s = 0; s < 3000; ++s) {
    MarkAll(live, s);
    for (int e = 0; e < kLatencyEventCount; ++e) {
      // The plant's file holds its own events, the "controller" file everything else.
      const bool own = e <= 1 || e == 10;
      (own ? plant : controller).push_back({s, static_cast<E>(e), 0, Stamp(s, e)});
    }
  }
  live.Finish();
  LatencyRecorder offline(16);  // a small window: only the sort makes this work
  std::vector<LatencyRecord> all = controller;
  all.insert(all.end(), plant.begin(), plant.end());
  offline.AddRecords(all);
  offline.Finish();
  EXPECT_EQ(offline.steps_completed(), 3000u);
  EXPECT_EQ(offline.stale_marks(), 0u);
  for (int e = 1; e < kLatencyEventCount; ++e) {
    EXPECT_EQ(offline.hop(static_cast<E>(e)).count(), live.hop(static_cast<E>(e)).count());
    EXPECT_EQ(offline.hop(static_cast<E>(e)).max_ns(), 10 * e);
  }
}

TEST(LatencyRecorder, MergeAddsCounts) {
  LatencyRecorder a, b;
  MarkAll(a, 0);
  MarkAll(b, 1);
  MarkAll(b, 2);
  a.Finish();
  b.Finish();
  a.Merge(b);
  EXPECT_EQ(a.loop().count(), 3u);
  EXPECT_EQ(a.steps_completed(), 3u);
}

TEST(LatencyRecorder, ZeroWindowIsRejected) {
  EXPECT_THROW(LatencyRecorder(0), std::invalid_argument);
}

}  // namespace latency_recorder_test
}  // namespace hgv::realtime
