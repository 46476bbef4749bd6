// hgv_can_gateway's core with a real cannelloni UDP end on 127.0.0.1: frames from the far end
// reach the CAN side, a malformed datagram from the far end is counted by the UDP end and
// forwards nothing, and the gateway's datagrams decode to the frames the CAN side wrote.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "can_gateway.h"
#include "hgv/can/cannelloni_bus.h"
#include "hgv/can/cannelloni_codec.h"
#include "hgv/can/memory_bus.h"
#include "udp_peer.h"

namespace hgv::can {
namespace gateway_udp_test {

using std::chrono::milliseconds;

std::vector<uint8_t> Datagram(uint8_t sequence, const CanFrame& f) {
  std::vector<uint8_t> bytes(cannelloni::kHeaderBytes + cannelloni::EncodedSize(f));
  cannelloni::EncodeHeader(sequence, 1, bytes.data());
  cannelloni::EncodeFrame(f, bytes.data() + cannelloni::kHeaderBytes);
  return bytes;
}

TEST(CanGatewayUdp, ForwardsDatagramsAndCountsMalformedOnes) {
  testing::UdpPeer far_end;  // the bridge's end of the link, by hand
  CannelloniOptions o;
  o.local_address = "127.0.0.1";
  o.local_port = 0;
  o.remote_address = "127.0.0.1";
  o.remote_port = far_end.port();
  CannelloniBus udp(o);
  udp.Open();
  ManualClock clock;
  MemoryBusHub hub(&clock);
  auto gw_can = hub.Attach("gateway-can");
  auto servo = hub.Attach("servo");
  gw_can->Open();
  servo->Open();
  CanGateway gateway(*gw_can, udp);

  CanFrame cmd;
  cmd.id = 0x110;
  cmd.dlc = 3;
  cmd.data = {7, 8, 9};
  far_end.SendTo(udp.bound_port(), Datagram(0, cmd));
  far_end.SendTo(udp.bound_port(), {0x02, 0x00});  // shorter than a header
  EXPECT_EQ(gateway.ForwardUdpToCan(milliseconds(2000)), 1u);
  gateway.ForwardUdpToCan(milliseconds(200));  // the malformed one, if it came second
  const ReadResult r = servo->Read(std::chrono::nanoseconds(0));
  ASSERT_EQ(r.status, ReadStatus::kFrame);
  EXPECT_EQ(r.frame.id, 0x110u);
  EXPECT_EQ(r.frame.data, cmd.data);
  EXPECT_EQ(servo->Read(std::chrono::nanoseconds(0)).status, ReadStatus::kTimeout);
  EXPECT_EQ(udp.cannelloni_stats().datagrams_malformed, 1u);
  EXPECT_EQ(gateway.counters().udp_to_can.frames, 1u);

  CanFrame fb;
  fb.id = 0x210;
  fb.dlc = 2;
  fb.data = {0x12, 0x34};
  ASSERT_EQ(servo->Write(fb), WriteStatus::kOk);
  EXPECT_EQ(gateway.ForwardCanToUdp(std::chrono::nanoseconds(0)), 1u);
  const std::vector<uint8_t> got = far_end.Receive();
  std::vector<CanFrame> frames;
  const auto status = cannelloni::DecodeDatagram(
      got.data(), got.size(),
      [&](const cannelloni::WireFrame& w) { frames.push_back(cannelloni::ToCanFrame(w)); });
  EXPECT_EQ(status.error, cannelloni::DecodeError::kNone);
  ASSERT_EQ(frames.size(), 1u) << "one frame per datagram: no batching";
  EXPECT_EQ(frames[0].id, 0x210u);
  EXPECT_EQ(frames[0].data, fb.data);
}

}  // namespace gateway_udp_test
}  // namespace hgv::can
