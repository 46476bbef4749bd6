// hgv_can_gateway's forwarding core (CanGateway) between two in-memory buses: one stands for the
// CAN interface (servos on it), the other for the UDP side (the bridge's end).
#include <gtest/gtest.h>

#include <chrono>

#include "can_gateway.h"
#include "hgv/can/memory_bus.h"

namespace hgv::can {
namespace gateway_test {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;

CanFrame Frame(uint32_t id, std::initializer_list<uint8_t> bytes, bool extended = false) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.dlc = static_cast<uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), f.data.begin());
  return f;
}

void ExpectSameFrame(const CanFrame& got, const CanFrame& sent) {
  EXPECT_EQ(got.id, sent.id);
  EXPECT_EQ(got.extended, sent.extended);
  EXPECT_EQ(got.dlc, sent.dlc);
  EXPECT_EQ(got.data, sent.data);
}

// Two hubs with a ManualClock each: a Read that finds nothing returns at once.
struct GatewayRig {
  ManualClock can_clock, udp_clock;
  MemoryBusHub can_hub{&can_clock}, udp_hub{&udp_clock};
  std::unique_ptr<MemoryBus> servo = can_hub.Attach("servo");
  std::unique_ptr<MemoryBus> gw_can = can_hub.Attach("gateway-can");
  std::unique_ptr<MemoryBus> gw_udp = udp_hub.Attach("gateway-udp");
  std::unique_ptr<MemoryBus> bridge = udp_hub.Attach("bridge");
  CanGateway gateway{*gw_can, *gw_udp};
  GatewayRig() {
    for (MemoryBus* b : {servo.get(), gw_can.get(), gw_udp.get(), bridge.get()}) b->Open();
  }
};

TEST(CanGateway, ForwardsEveryFrameBothWaysUnchangedAndInOrder) {
  GatewayRig rig;
  const CanFrame cmd1 = Frame(0x110, {1, 2, 3, 4, 5, 6, 7, 8});
  const CanFrame cmd2 = Frame(0x111, {9});
  const CanFrame ext = Frame(0x18FF0010, {0xAA, 0x55}, true);
  for (const CanFrame& f : {cmd1, cmd2, ext}) ASSERT_EQ(rig.bridge->Write(f), WriteStatus::kOk);
  EXPECT_EQ(rig.gateway.ForwardUdpToCan(nanoseconds(0)), 3u);
  for (const CanFrame& f : {cmd1, cmd2, ext}) {
    const ReadResult r = rig.servo->Read(nanoseconds(0));
    ASSERT_EQ(r.status, ReadStatus::kFrame);
    ExpectSameFrame(r.frame, f);
  }
  const CanFrame feedback = Frame(0x210, {0x10, 0x20, 0x30});
  ASSERT_EQ(rig.servo->Write(feedback), WriteStatus::kOk);
  EXPECT_EQ(rig.gateway.ForwardCanToUdp(nanoseconds(0)), 1u);
  const ReadResult r = rig.bridge->Read(nanoseconds(0));
  ASSERT_EQ(r.status, ReadStatus::kFrame);
  ExpectSameFrame(r.frame, feedback);
  // Nothing echoed back to where it came from, nothing left over.
  EXPECT_EQ(rig.bridge->Read(nanoseconds(0)).status, ReadStatus::kTimeout);
  EXPECT_EQ(rig.servo->Read(nanoseconds(0)).status, ReadStatus::kTimeout);
  const GatewayCounters c = rig.gateway.counters();
  EXPECT_EQ(c.udp_to_can.frames, 3u);
  EXPECT_EQ(c.can_to_udp.frames, 1u);
  EXPECT_EQ(c.udp_to_can.dropped + c.can_to_udp.dropped, 0u);
}

TEST(CanGateway, ARefusedWriteIsADropAndTheNextFrameStillGoesThrough) {
  GatewayRig rig;
  rig.gw_udp->FailNextWrites(1, WriteStatus::kWouldBlock);
  ASSERT_EQ(rig.servo->Write(Frame(0x210, {1})), WriteStatus::kOk);
  ASSERT_EQ(rig.servo->Write(Frame(0x211, {2})), WriteStatus::kOk);
  EXPECT_EQ(rig.gateway.ForwardCanToUdp(nanoseconds(0)), 1u);
  const ReadResult r = rig.bridge->Read(nanoseconds(0));
  ASSERT_EQ(r.status, ReadStatus::kFrame);
  EXPECT_EQ(r.frame.id, 0x211u);
  const GatewayCounters c = rig.gateway.counters();
  EXPECT_EQ(c.can_to_udp.dropped, 1u);
  EXPECT_EQ(c.can_to_udp.frames, 1u);
}

TEST(CanGateway, ErrorFramesAreCountedNotForwarded) {
  GatewayRig rig;
  BusErrorReport off;
  off.bus_off = true;
  rig.can_hub.InjectError(off);
  EXPECT_EQ(rig.gateway.ForwardCanToUdp(nanoseconds(0)), 0u);
  EXPECT_EQ(rig.bridge->Read(nanoseconds(0)).status, ReadStatus::kTimeout);
  EXPECT_EQ(rig.gateway.counters().can_to_udp.bus_errors, 1u);
}

TEST(CanGateway, ItsThreadsForwardBothWaysUntilStopped) {
  // Real waiting (no ManualClock): the threads block in Read and wake on each frame.
  MemoryBusHub can_hub, udp_hub;
  auto servo = can_hub.Attach("servo");
  auto gw_can = can_hub.Attach("gateway-can");
  auto gw_udp = udp_hub.Attach("gateway-udp");
  auto bridge = udp_hub.Attach("bridge");
  for (MemoryBus* b : {servo.get(), gw_can.get(), gw_udp.get(), bridge.get()}) b->Open();
  CanGateway gateway(*gw_can, *gw_udp);
  gateway.Start();
  for (uint8_t k = 0; k < 20; ++k) {
    ASSERT_EQ(bridge->Write(Frame(0x110, {k})), WriteStatus::kOk);
    const ReadResult cmd = servo->Read(milliseconds(5000));
    ASSERT_EQ(cmd.status, ReadStatus::kFrame) << "command " << int{k};
    EXPECT_EQ(cmd.frame.data[0], k);
    ASSERT_EQ(servo->Write(Frame(0x210, {static_cast<uint8_t>(100 + k)})), WriteStatus::kOk);
    const ReadResult fb = bridge->Read(milliseconds(5000));
    ASSERT_EQ(fb.status, ReadStatus::kFrame) << "feedback " << int{k};
    EXPECT_EQ(fb.frame.data[0], 100 + k);
  }
  gateway.Stop();
  ASSERT_EQ(bridge->Write(Frame(0x110, {0xFF})), WriteStatus::kOk);
  EXPECT_EQ(servo->Read(milliseconds(200)).status, ReadStatus::kTimeout)
      << "stopped, yet forwarded";
  const GatewayCounters c = gateway.counters();
  EXPECT_EQ(c.udp_to_can.frames, 20u);
  EXPECT_EQ(c.can_to_udp.frames, 20u);
}

}  // namespace gateway_test
}  // namespace hgv::can
