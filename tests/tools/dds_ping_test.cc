// The bare DDS ping-pong of the latency benchmark with the bench's own QoS file: every ping is
// accounted for (answered or lost), each answer is timed both ways, and the two one-way times
// make up the round trip (one clock on one host). No timing thresholds.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "dds_ping.h"
#include "dds_variants.h"
#include "hgv/dds/security.h"

namespace hgv::latency {
namespace dds_ping_test {

const std::string kQos = std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml";

// 200 WaitSet pings (20 warm-up) on a domain of its own: domain_base + pid % 50.
DdsPingOptions WaitSetOptions(int domain_base) {
  DdsPingOptions o;
  o.qos_file = kQos;
  o.domain_id = domain_base + static_cast<int>(getpid() % 50);
  o.count = 200;
  o.warmup = 20;
  o.timeout_s = 1.0;
  o.wait = DdsWait::kWaitSet;
  return o;
}

// Runs the ping with `o` against a pong in another thread; *answers: the pings the pong answered.
DdsPingResult PingAgainstPong(const DdsPingOptions& o, uint64_t* answers) {
  std::atomic<bool> stop{false};
  std::thread pong([&] { *answers = RunDdsPong(o, stop); });
  const DdsPingResult r = RunDdsPing(o);
  stop = true;
  pong.join();
  return r;
}

TEST(DdsPing, EveryPingIsAnsweredOrCountedLostAndBothDirectionsAreTimed) {
  DdsPingOptions o;
  o.qos_file = kQos;
  o.domain_id = 150 + static_cast<int>(getpid() % 50);
  o.count = 300;
  o.warmup = 20;
  o.rate_hz = 1000.0;
  o.timeout_s = 1.0;
  uint64_t answers = 0;
  const DdsPingResult r = PingAgainstPong(o, &answers);
  EXPECT_EQ(r.sent, o.count);
  EXPECT_EQ(r.rtt.count() + r.lost, r.sent);
  EXPECT_GT(r.rtt.count(), 0u);
  EXPECT_GE(answers, r.rtt.count());
  EXPECT_EQ(r.forward.count(), r.rtt.count());
  EXPECT_EQ(r.backward.count(), r.rtt.count());
  EXPECT_EQ(r.forward.negative_count(), 0u);  // the pong's stamp is on the ping's clock
  EXPECT_EQ(r.backward.negative_count(), 0u);
  // forward + backward == rtt sample by sample, hence in the means (up to the histogram's
  // exact sums: count, sum, min, max are exact).
  EXPECT_NEAR(r.forward.mean_ns() + r.backward.mean_ns(), r.rtt.mean_ns(), 1.0);
  EXPECT_LE(r.forward.max_ns(), r.rtt.max_ns());
}

// The minimal ping-pong (WaitSet, no listener) on an alternative profile of the file: the same
// accounting, and the write call is timed apart (inside the round trip).
TEST(DdsPing, WaitSetPingPongOnANamedProfileAccountsForEveryPingToo) {
  DdsPingOptions o = WaitSetOptions(100);
  o.ping_profile = o.pong_profile = "alt_shm";
  uint64_t answers = 0;
  const DdsPingResult r = PingAgainstPong(o, &answers);
  EXPECT_EQ(r.sent, o.count);
  EXPECT_EQ(r.rtt.count() + r.lost, r.sent);
  EXPECT_GT(r.rtt.count(), 0u);
  EXPECT_GE(answers, r.rtt.count());
  EXPECT_EQ(r.write.count(), r.sent);
  EXPECT_LE(r.write.min_ns(), r.rtt.min_ns());
  EXPECT_NEAR(r.forward.mean_ns() + r.backward.mean_ns(), r.rtt.mean_ns(), 1.0);
}

// The latency benchmark's secured ping-pong: both sides with DDS-Security (their certificates
// latency_ping and latency_pong, the loop topics' _secured profiles) account for every ping as
// the unsecured one does; the benchmark's secured rows are exactly these, each paired with the
// unsecured row it is the ratio to.
TEST(DdsPing, SecuredPingPongAccountsForEveryPingAndIsPairedWithItsUnsecuredRow) {
  DdsPingOptions o = WaitSetOptions(50);
  o.ping_profile = "measurement_secured";
  o.pong_profile = "surface_command_secured";
  o.security_dir = std::string(HGV_TEST_WORK_DIR) + "/secured_ping";
  for (const char* side : {"latency_ping", "latency_pong"}) {
    dds::WriteSecurityProfile(HGV_SECURITY_KEYS_DIR, side, o.security_dir + "/" + side + ".xml");
  }
  uint64_t answers = 0;
  const DdsPingResult r = PingAgainstPong(o, &answers);
  EXPECT_EQ(r.sent, o.count);
  EXPECT_EQ(r.rtt.count() + r.lost, r.sent);
  EXPECT_GT(r.rtt.count(), 0u);
  EXPECT_GE(answers, r.rtt.count());

  int secured = 0;
  for (const DdsVariant& v : DdsVariants(false)) {
    if (!v.secured) continue;
    ++secured;
    EXPECT_EQ(v.ping_profile, "measurement_secured") << v.key;
    EXPECT_TRUE(v.unsecured == kMinimalDdsKey || v.unsecured == kBenchEndpointsKey) << v.key;
  }
  EXPECT_EQ(secured, 2);
}

TEST(DdsPing, WaitWordsAndAMissingProfileAreNamed) {
  EXPECT_EQ(ParseDdsWait("waitset"), DdsWait::kWaitSet);
  EXPECT_STREQ(DdsWaitName(ParseDdsWait("listener")), "listener");
  try {
    ParseDdsWait("poll");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'poll'"), std::string::npos) << e.what();
  }
  DdsPingOptions o;
  o.qos_file = kQos;
  o.domain_id = 100 + static_cast<int>(getpid() % 50);
  o.wait = DdsWait::kWaitSet;
  o.ping_profile = "no_such_profile";
  try {
    RunDdsPing(o);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_profile"), std::string::npos) << e.what();
  }
}

TEST(DdsPing, MissingProfileFileAndNonsenseOptionsAreNamed) {
  DdsPingOptions o;
  o.qos_file = kQos;
  o.count = 0;
  EXPECT_THROW(RunDdsPing(o), std::invalid_argument);
  o.count = 10;
  o.timeout_s = 0.0;
  EXPECT_THROW(RunDdsPing(o), std::invalid_argument);
  o.timeout_s = 0.1;
  o.qos_file = "/nonexistent/qos.xml";
  try {
    RunDdsPing(o);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/qos.xml"), std::string::npos) << e.what();
  }
}

}  // namespace dds_ping_test
}  // namespace hgv::latency
