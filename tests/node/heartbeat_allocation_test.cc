// A participant's heartbeat while it runs: the step loops beat every heartbeat period, so Beat
// adds no allocation of its own on the calling thread to Fast DDS's write (counted against a
// bare write of the same topic), and the sample still carries the participant, the step, the
// state and the detail (cut at the 255 characters Heartbeat.detail holds).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <string>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "hgv/node/bench_node.h"
#include "support/allocation_counter.h"

namespace hgv::dds {
namespace heartbeat_allocation_test {

bench::BenchConfig TestBench() {
  bench::BenchConfig bench;
  bench.dds.qos_profiles = std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml";
  bench.dds.domain_id = 1 + (getpid() * 7 + 3) % 200;  // a domain of its own
  bench.supervision.heartbeat_period_s = 0.0;          // every Beat publishes
  return bench;
}

TEST(BenchNodeHeartbeat, BeatingAllocatesNoMoreThanFastDdsOwnWriteAndSaysWhatWasBeaten) {
  // The launcher reads heartbeats in another process; in this one Fast DDS would hand each
  // sample to the reader on the writer's thread (intraprocess delivery), which is not the node's.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  const bench::BenchConfig bench = TestBench();
  BenchNode node("plant", bench, NodeOptions{});
  // The baseline: another participant's bare write of a heartbeat sample, same topic and reader.
  // Fast DDS 2.9.1's reliable writer allocates on every write by itself (small std::function
  // captures in StatefulWriter), which no caller can avoid.
  DdsParticipant bridge(bench.dds.qos_profiles, bench.dds.participant_profile, bench.dds.domain_id,
                        "bridge");
  DdsParticipant launcher(bench.dds.qos_profiles, bench.dds.participant_profile,
                          bench.dds.domain_id, "launcher");
  Wakeup wakeup;
  TopicWriter<msg::HeartbeatPubSubType> bare(bridge, kHeartbeatTopic, &wakeup);
  TopicReader<msg::HeartbeatPubSubType> beats(launcher, kHeartbeatTopic, &wakeup);
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(10), [&] {
    return beats.matched() == 2 && bare.matched() == 1;
  })) << "the heartbeat reader was not matched with both writers within 10 s";
  msg::Heartbeat sample;
  sample.participant("bridge");
  sample.detail("deadline misses 0");
  bare.Write(sample);  // the writers' first samples
  node.Beat(NodeState::kRunning, 1, "warm-up");

  constexpr int kBeats = 200;
  long bare_allocations = 0, beat_allocations = 0;
  {
    test::CountAllocations count;
    for (int i = 0; i < kBeats; ++i) bare.Write(sample);
    bare_allocations = count.count();
  }
  {
    test::CountAllocations count;
    for (int i = 2; i < kBeats + 2; ++i) {
      char detail[48];
      std::snprintf(detail, sizeof detail, "deadline misses %d", i);
      node.Beat(NodeState::kRunning, static_cast<std::uint64_t>(i), detail);
    }
    beat_allocations = count.count();
  }
  // Fast DDS's own count varies by a few with the acknowledgements' timing (2400 to 2490 in 200
  // writes here); one allocation of Beat's own per beat would add 200.
  EXPECT_LE(beat_allocations, bare_allocations + kBeats / 2)
      << "Beat allocates beyond Fast DDS's write (" << bare_allocations << " in " << kBeats
      << " bare writes)";

  const std::string long_detail(300, 'x');
  node.Beat(NodeState::kFailed, 500, long_detail);
  msg::Heartbeat got, last;
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(5), [&] {
    while (beats.Take(got)) {
      if (got.participant() == std::string("plant")) last = got;
    }
    return last.stamp().step() == 500;
  })) << "the last heartbeat did not arrive";
  EXPECT_EQ(last.state(), static_cast<std::uint8_t>(NodeState::kFailed));
  EXPECT_EQ(std::string(last.detail()), std::string(255, 'x'));
}

}  // namespace heartbeat_allocation_test
}  // namespace hgv::dds
