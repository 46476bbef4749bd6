// The CAN ping-pong over two cannelloni buses on 127.0.0.1: every ping answered and timed.
// Figures are printed, not asserted.

#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <thread>

#include "hgv/can/cannelloni_bus.h"
#include "can_ping.h"
#include "hgv/realtime/latency_report.h"

namespace hgv::realtime {
namespace cannelloni_ping_test {

TEST(CanPing, EveryPingIsAnsweredAndTimed) {
  can::CannelloniOptions o;
  o.local_address = "127.0.0.1";
  o.local_port = 0;
  o.remote_address = "127.0.0.1";
  can::CannelloniBus a(o), b(o);
  a.Open();
  b.Open();
  a.SetRemote("127.0.0.1", b.bound_port());
  b.SetRemote("127.0.0.1", a.bound_port());
  CanPingOptions opts;
  opts.count = 500;
  opts.warmup = 20;
  opts.rate_hz = 0.0;
  opts.timeout_ns = 1'000'000'000;
  std::atomic<bool> stop{false};
  uint64_t pongs = 0;
  std::thread pong([&] { pongs = RunCanPong(b, opts, stop); });
  const CanPingResult r = RunCanPing(a, opts);
  stop = true;
  pong.join();
  EXPECT_EQ(r.sent, 500u);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_EQ(r.rtt.count(), 500u);
  EXPECT_EQ(pongs, 520u);
  EXPECT_GT(r.rtt.min_ns(), 0);
  // The kernel stamped the answer before Read returned it.
  EXPECT_LE(r.rtt_kernel.ValueAtPercentile(50.0), r.rtt.ValueAtPercentile(50.0) * 1.01 + 1000);
  PrintSummaryHeader(std::cout);
  PrintSummaryRow(std::cout, "cannelloni loopback round trip", r.rtt);
}

TEST(CanPing, RejectsNonsenseOptions) {
  can::CannelloniOptions o;
  o.local_address = "127.0.0.1";
  o.local_port = 0;
  can::CannelloniBus a(o);
  CanPingOptions bad;
  bad.count = 0;
  EXPECT_THROW(RunCanPing(a, bad), std::invalid_argument);
  bad = CanPingOptions{};
  bad.pong_id = bad.ping_id;
  EXPECT_THROW(RunCanPing(a, bad), std::invalid_argument);
}

}  // namespace cannelloni_ping_test
}  // namespace hgv::realtime
