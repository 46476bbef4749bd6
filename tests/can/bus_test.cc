// The in-memory bus (filters, write failures, error frames) and the bit-rate emulation: frame
// lengths from the CAN 2.0 frame format, and frame arrival times on a manual clock.

#include <gtest/gtest.h>

#include <linux/can.h>
#include <linux/can/error.h>

#include "hgv/can/bitrate_bus.h"
#include "hgv/can/memory_bus.h"

namespace hgv::can {
namespace bus_test {

using std::chrono::microseconds;
using std::chrono::nanoseconds;

CanFrame Frame(uint32_t id, uint8_t dlc = 8) {
  CanFrame f;
  f.id = id;
  f.dlc = dlc;
  return f;
}

TEST(MemoryBus, DeliversToOthersThroughTheirFilters) {
  MemoryBusHub hub;
  auto a = hub.Attach("a"), b = hub.Attach("b"), c = hub.Attach("c");
  a->Open();
  b->Open();
  c->Open();
  b->SetFilters({{0x210, 0x7FF, false}});
  ASSERT_EQ(a->Write(Frame(0x210)), WriteStatus::kOk);
  ASSERT_EQ(a->Write(Frame(0x211)), WriteStatus::kOk);
  EXPECT_EQ(a->pending(), 0u);  // not to itself
  EXPECT_EQ(b->pending(), 1u);
  EXPECT_EQ(c->pending(), 2u);
  EXPECT_EQ(b->Read(nanoseconds(0)).frame.id, 0x210u);
}

TEST(MemoryBus, InjectedWriteFailuresAndErrorFrames) {
  ManualClock clock;
  MemoryBusHub hub(&clock);
  auto a = hub.Attach("a"), b = hub.Attach("b");
  a->Open();
  b->Open();
  a->FailNextWrites(2);
  EXPECT_EQ(a->Write(Frame(1)), WriteStatus::kWouldBlock);
  EXPECT_EQ(a->Write(Frame(1)), WriteStatus::kWouldBlock);
  EXPECT_EQ(a->Write(Frame(1)), WriteStatus::kOk);
  EXPECT_EQ(a->stats().write_would_block, 2u);
  BusErrorReport off;
  off.error_class = CAN_ERR_BUSOFF;
  off.bus_off = true;
  hub.InjectError(off);
  b->Read(nanoseconds(0));  // the frame
  const ReadResult r = b->Read(nanoseconds(0));
  EXPECT_EQ(r.status, ReadStatus::kBusError);
  EXPECT_TRUE(b->stats().bus_off);
  // An empty read on a manual clock lets the time pass.
  const int64_t t = clock.now_ns();
  EXPECT_EQ(b->Read(microseconds(500)).status, ReadStatus::kTimeout);
  EXPECT_EQ(clock.now_ns() - t, 500'000);
}

TEST(ErrorFrame, DecodesClassAndControllerState) {
  uint8_t data[8] = {0, CAN_ERR_CRTL_TX_PASSIVE, 0, 0, 0, 0, 0, 0};
  const BusErrorReport r = DecodeErrorFrame(CAN_ERR_CRTL | CAN_ERR_BUSOFF, data, 8);
  EXPECT_TRUE(r.bus_off);
  EXPECT_TRUE(r.error_passive);
  EXPECT_FALSE(r.restarted);
  EXPECT_EQ(r.Describe(), "controller,bus_off,error_passive");
}

// Worst case (Davis, Burns, Bril, Lukkien 2007): 8n + g + 13 + floor((g + 8n - 1)/4), g = 34
// (11-bit) or 54 (29-bit): 55 + 10n and 80 + 10n bits.
TEST(BitTiming, WorstCaseFrameBits) {
  EXPECT_EQ(WorstCaseFrameBits(0, false), 55);
  EXPECT_EQ(WorstCaseFrameBits(8, false), 135);
  EXPECT_EQ(WorstCaseFrameBits(1, false), 65);
  EXPECT_EQ(WorstCaseFrameBits(0, true), 80);
  EXPECT_EQ(WorstCaseFrameBits(8, true), 160);
  EXPECT_EQ(FrameDurationNs(8, false, 500'000), 270'000);
  EXPECT_EQ(FrameDurationNs(8, false, 1'000'000), 135'000);
}

TEST(BitrateBus, SendsFramesBackToBackAndLowestIdFirst) {
  ManualClock clock;
  MemoryBusHub hub(&clock);
  BitrateEmulatingBus a(hub.Attach("a"), 500'000);
  auto b = hub.Attach("b");
  a.Open();
  b->Open();
  const int64_t t0 = clock.now_ns();
  a.Write(Frame(0x300));  // starts at once
  a.Write(Frame(0x200));
  a.Write(Frame(0x100));  // waits, but wins the arbitration against 0x200
  EXPECT_EQ(b->pending(), 0u);
  std::vector<std::pair<uint32_t, int64_t>> arrived;
  while (clock.now_ns() - t0 < 2'000'000) {
    a.Read(microseconds(5));
    for (ReadResult r = b->Read(nanoseconds(0)); r.status == ReadStatus::kFrame;
         r = b->Read(nanoseconds(0))) {
      arrived.emplace_back(r.frame.id, r.frame.timestamp_ns - t0);
    }
  }
  ASSERT_EQ(arrived.size(), 3u);
  EXPECT_EQ(arrived[0].first, 0x300u);
  EXPECT_EQ(arrived[1].first, 0x100u);
  EXPECT_EQ(arrived[2].first, 0x200u);
  // 270 us per 8-byte frame at 500 kbit/s; the read loop steps by 5 us.
  EXPECT_NEAR(arrived[0].second, 270'000, 5'000);
  EXPECT_NEAR(arrived[1].second, 540'000, 5'000);
  EXPECT_NEAR(arrived[2].second, 810'000, 5'000);
}

TEST(BitrateBus, ReceivedFramesArriveWhenTheirLastBitWould) {
  ManualClock clock;
  MemoryBusHub hub(&clock);
  BitrateEmulatingBus a(hub.Attach("a"), 1'000'000);
  auto b = hub.Attach("b");
  a.Open();
  b->Open();
  const int64_t t0 = clock.now_ns();
  b->Write(Frame(0x210));
  b->Write(Frame(0x211));
  const ReadResult first = a.Read(microseconds(1000));
  ASSERT_EQ(first.status, ReadStatus::kFrame);
  EXPECT_EQ(first.frame.timestamp_ns - t0, 135'000);
  EXPECT_GE(clock.now_ns() - t0, 135'000);
  const ReadResult second = a.Read(microseconds(1000));
  ASSERT_EQ(second.status, ReadStatus::kFrame);
  EXPECT_EQ(second.frame.timestamp_ns - t0, 270'000);  // serialized behind the first
}

TEST(BitrateBus, FullQueueIsWouldBlock) {
  MemoryBusHub hub;
  BitrateEmulatingBus a(hub.Attach("a"), 500'000, 2);
  a.Open();
  EXPECT_EQ(a.Write(Frame(1)), WriteStatus::kOk);  // in flight
  EXPECT_EQ(a.Write(Frame(2)), WriteStatus::kOk);
  EXPECT_EQ(a.Write(Frame(3)), WriteStatus::kOk);
  EXPECT_EQ(a.Write(Frame(4)), WriteStatus::kWouldBlock);
}

}  // namespace bus_test
}  // namespace hgv::can
