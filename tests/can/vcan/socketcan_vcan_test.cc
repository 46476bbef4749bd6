// SocketCanBus on a real vcan0 (run through vcan_run.sh: host or user-mode Linux): filters,
// kernel timestamps, read timeouts, error frames and bus-off, and ENOBUFS that never blocks.

#include <gtest/gtest.h>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "hgv/can/socketcan_bus.h"

namespace hgv::can {
namespace socketcan_vcan_test {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;

CanFrame Frame(uint32_t id, std::initializer_list<uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), f.data.begin());
  return f;
}

// Sends a raw frame with flag bits (error frames), which CanBus::Write does not do.
void SendRaw(canid_t id, const uint8_t* data) {
  const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  ASSERT_GE(fd, 0);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(if_nametoindex("vcan0"));
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  can_frame f{};
  f.can_id = id;
  f.len = 8;
  std::memcpy(f.data, data, 8);
  ASSERT_EQ(write(fd, &f, sizeof f), static_cast<ssize_t>(sizeof f));
  close(fd);
}

TEST(SocketCan, UnknownInterfaceIsNamedInTheError) {
  SocketCanBus bus("nosuchcan7");
  try {
    bus.Open();
    FAIL() << "opened";
  } catch (const CanBusError& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchcan7"), std::string::npos) << e.what();
  }
}

TEST(SocketCan, FiltersTimestampsAndData) {
  SocketCanBus a("vcan0"), b("vcan0");
  a.Open();
  b.Open();
  b.SetFilters({{0x210, 0x7FF, false}, {0x1ABCDE0, 0x1FFFFFF0, true}});
  const int64_t before = b.NowNs();
  ASSERT_EQ(a.Write(Frame(0x211, {9})), WriteStatus::kOk);
  ASSERT_EQ(a.Write(Frame(0x210, {1, 2, 3, 4, 5, 6, 7, 8})), WriteStatus::kOk);
  CanFrame ext = Frame(0x1ABCDE5, {0xAA});
  ext.extended = true;
  ASSERT_EQ(a.Write(ext), WriteStatus::kOk);
  ReadResult r = b.Read(milliseconds(500));
  const int64_t after = b.NowNs();
  ASSERT_EQ(r.status, ReadStatus::kFrame);
  EXPECT_EQ(r.frame.id, 0x210u);  // 0x211 filtered out
  EXPECT_EQ(r.frame.dlc, 8);
  EXPECT_EQ(r.frame.data[7], 8);
  // The kernel's receive time, moved to the monotonic clock, lies between write and read.
  EXPECT_GE(r.frame.timestamp_ns, before - 1'000'000);
  EXPECT_LE(r.frame.timestamp_ns, after + 1'000'000);
  r = b.Read(milliseconds(500));
  ASSERT_EQ(r.status, ReadStatus::kFrame);
  EXPECT_TRUE(r.frame.extended);
  EXPECT_EQ(r.frame.id, 0x1ABCDE5u);
  EXPECT_EQ(b.Read(nanoseconds(0)).status, ReadStatus::kTimeout);
  EXPECT_EQ(a.Read(nanoseconds(0)).status, ReadStatus::kTimeout);  // not its own frames
}

TEST(SocketCan, ReadWaitsNoLongerThanItsTimeout) {
  SocketCanBus b("vcan0");
  b.Open();
  b.SetFilters({{0x7FE, 0x7FF, false}});
  const int64_t t0 = b.NowNs();
  EXPECT_EQ(b.Read(milliseconds(30)).status, ReadStatus::kTimeout);
  const int64_t waited = b.NowNs() - t0;
  EXPECT_GE(waited, 29'000'000);
  EXPECT_LT(waited, 500'000'000);
}

TEST(SocketCan, ErrorFramesReportBusOffAndRestart) {
  SocketCanBus b("vcan0");
  b.Open();
  const uint8_t zero[8] = {};
  SendRaw(CAN_ERR_FLAG | CAN_ERR_BUSOFF, zero);
  ReadResult r = b.Read(milliseconds(500));
  ASSERT_EQ(r.status, ReadStatus::kBusError);
  EXPECT_TRUE(r.error.bus_off);
  EXPECT_TRUE(b.stats().bus_off);
  EXPECT_EQ(b.stats().bus_off_events, 1u);
  const uint8_t passive[8] = {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 0, 0};
  SendRaw(CAN_ERR_FLAG | CAN_ERR_CRTL | CAN_ERR_RESTARTED, passive);
  r = b.Read(milliseconds(500));
  ASSERT_EQ(r.status, ReadStatus::kBusError);
  EXPECT_TRUE(r.error.restarted);
  EXPECT_TRUE(r.error.error_passive);
  EXPECT_FALSE(b.stats().bus_off);
  EXPECT_EQ(b.stats().error_frames, 2u);
}

TEST(SocketCan, FullQueueIsWouldBlockAndNeverBlocks) {
  ASSERT_EQ(std::system("tc qdisc replace dev vcan0 root netem delay 300ms limit 3"), 0)
      << "needs root, tc and sch_netem";
  SocketCanBus a("vcan0");
  a.Open();
  int would_block = 0, ok = 0;
  const int64_t t0 = a.NowNs();
  for (int i = 0; i < 10; ++i) {
    const WriteStatus s = a.Write(Frame(0x300, {static_cast<uint8_t>(i)}));
    if (s == WriteStatus::kWouldBlock) ++would_block;
    if (s == WriteStatus::kOk) ++ok;
  }
  const int64_t took = a.NowNs() - t0;
  std::system("tc qdisc del dev vcan0 root");
  EXPECT_EQ(ok, 3);  // the qdisc's limit
  EXPECT_EQ(would_block, 7);
  EXPECT_EQ(a.stats().write_would_block, 7u);
  EXPECT_LT(took, 100'000'000);  // far below the 300 ms a blocking write would wait
}

}  // namespace socketcan_vcan_test
}  // namespace hgv::can

namespace hgv::can {
namespace socketcan_vcan_test {

// vcan has no CAN controller: netlink gives no IFLA_CAN_STATE, so the bridge never takes a
// bus-off from error frames on it; "lo" is no CAN interface at all.
TEST(SocketCanVcan, ControllerStateOfVcanIsUnknown) {
  SocketCanBus bus("vcan0");
  bus.Open();
  const ControllerStatus s = bus.QueryController();
  EXPECT_EQ(s.state, ControllerState::kUnknown);
  EXPECT_EQ(s.tx_errors, -1);
  EXPECT_EQ(SocketCanBus("lo").QueryController().state, ControllerState::kUnknown);
  EXPECT_EQ(SocketCanBus("no_such_if").QueryController().state, ControllerState::kUnknown);
}

}  // namespace socketcan_vcan_test
}  // namespace hgv::can
