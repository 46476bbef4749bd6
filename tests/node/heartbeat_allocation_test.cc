// A participant's heartbeat while it runs: the step loops beat every heartbeat period, so Beat
// adds no allocation of its own on the calling thread to Fast DDS's write (counted against a
// bare write of the same topic), and the sample still carries the participant, the step, the
// state and the detail (cut at the 255 characters Heartbeat.detail holds).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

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
  msg::Heartbeat sample, got, last;
  sample.participant("bridge");
  sample.detail("deadline misses 0");
  bare.Write(sample);  // the writers' first samples
  // The reader matching the node's writer does not make the writer match the reader (a sample
  // written before that is lost): beat until one arrives.
  bool arrived = false;
  for (int i = 0; i < 500 && !arrived; ++i) {
    node.Beat(NodeState::kRunning, 1, "warm-up");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    while (beats.Take(got)) arrived = arrived || got.participant() == std::string("plant");
  }
  ASSERT_TRUE(arrived) << "no heartbeat of the node within 10 s";

  // Fast DDS's own count per burst grows with the acknowledgements' timing (2400 to 2560 in 200
  // writes on this machine, more under load), so each side's least of five bursts is compared;
  // one allocation of Beat's own per beat would add 200 to every burst.
  constexpr int kBeats = 200, kRounds = 5;
  long bare_allocations = -1, beat_allocations = -1;
  const auto least = [](long& so_far, long count) {
    so_far = so_far < 0 ? count : std::min(so_far, count);
  };
  for (int round = 0; round < kRounds; ++round) {
    {
      test::CountAllocations count;
      for (int i = 0; i < kBeats; ++i) bare.Write(sample);
      least(bare_allocations, count.count());
    }
    test::CountAllocations count;
    for (int i = 2; i < kBeats + 2; ++i) {
      char detail[48];
      std::snprintf(detail, sizeof detail, "deadline misses %d", i);
      node.Beat(NodeState::kRunning, static_cast<std::uint64_t>(i), detail);
    }
    least(beat_allocations, count.count());
  }
  EXPECT_LE(beat_allocations, bare_allocations + kBeats / 2)
      << "Beat allocates beyond Fast DDS's write (" << bare_allocations << " in " << kBeats
      << " bare writes)";

  const std::string long_detail(300, 'x');
  node.Beat(NodeState::kFailed, 500, long_detail);
  int taken = 0;
  // The burst above overflowed the reader's 16 samples per participant: the samples it refused
  // come back (or are skipped) only at the writer's next reliability heartbeat, every 3 s by
  // default, and later on a loaded machine.
  ASSERT_TRUE(wakeup.WaitFor(std::chrono::seconds(30),
                             [&] {
                               while (beats.Take(got)) {
                                 ++taken;
                                 if (got.participant() == std::string("plant")) last = got;
                               }
                               return last.stamp().step() == 500;
                             }))
      << "the last heartbeat did not arrive: " << taken << " taken, the plant's last at step "
      << last.stamp().step();
  EXPECT_EQ(last.state(), static_cast<std::uint8_t>(NodeState::kFailed));
  EXPECT_EQ(std::string(last.detail()), std::string(255, 'x'));
}

}  // namespace heartbeat_allocation_test
}  // namespace hgv::dds
