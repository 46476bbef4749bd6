// CannelloniBus over real UDP sockets on 127.0.0.1: two buses exchanging frames, batching, and a
// hand-driven peer sending what a gateway, a broken gateway or a stranger would send.

#include "hgv/can/cannelloni_bus.h"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>

#include <chrono>
#include <stdexcept>

#include "udp_peer.h"

namespace hgv::can {
namespace cannelloni_bus_test {

using std::chrono::milliseconds;
using testing::UdpPeer;

CannelloniOptions Loopback() {
  CannelloniOptions o;
  o.local_address = "127.0.0.1";
  o.local_port = 0;
  o.remote_address = "127.0.0.1";
  o.remote_port = 9;  // replaced once the peer's port is known
  return o;
}

CanFrame Frame(uint32_t id, bool ext, uint8_t dlc, uint8_t fill) {
  CanFrame f;
  f.id = id;
  f.extended = ext;
  f.dlc = dlc;
  for (uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<uint8_t>(fill + i);
  return f;
}

// Two buses pointed at each other.
struct Pair {
  explicit Pair(CannelloniOptions a_opts = Loopback(), CannelloniOptions b_opts = Loopback())
      : a(a_opts), b(b_opts) {
    a.Open();
    b.Open();
    a.SetRemote("127.0.0.1", b.bound_port());
    b.SetRemote("127.0.0.1", a.bound_port());
  }
  CannelloniBus a;
  CannelloniBus b;
};

TEST(CannelloniBus, TwoBusesExchangeFramesBothWays) {
  Pair p;
  const CanFrame sent[] = {Frame(0x123, false, 3, 0x10), Frame(0x1ABCDE0, true, 8, 0x80),
                           Frame(0x7FF, false, 0, 0)};
  const int64_t before = p.a.NowNs();
  for (const CanFrame& f : sent) ASSERT_EQ(p.a.Write(f), WriteStatus::kOk);
  for (const CanFrame& f : sent) {
    const ReadResult r = p.b.Read(milliseconds(1000));
    ASSERT_EQ(r.status, ReadStatus::kFrame);
    EXPECT_EQ(r.frame.id, f.id);
    EXPECT_EQ(r.frame.extended, f.extended);
    EXPECT_EQ(r.frame.dlc, f.dlc);
    EXPECT_EQ(r.frame.data, f.data);
    // Kernel receive stamp on the monotonic clock: after the send began, not in the future.
    EXPECT_GE(r.frame.timestamp_ns, before - 1'000'000);  // REALTIME->MONOTONIC offset jitter
    EXPECT_LE(r.frame.timestamp_ns, p.b.NowNs() + 1'000'000);
  }
  ASSERT_EQ(p.b.Write(Frame(0x321, false, 1, 0x42)), WriteStatus::kOk);
  const ReadResult back = p.a.Read(milliseconds(1000));
  ASSERT_EQ(back.status, ReadStatus::kFrame);
  EXPECT_EQ(back.frame.id, 0x321u);
  EXPECT_EQ(p.a.stats().frames_written, 3u);
  EXPECT_EQ(p.b.stats().frames_read, 3u);
  EXPECT_EQ(p.a.cannelloni_stats().datagrams_sent, 3u);  // no batching: one datagram per frame
}

TEST(CannelloniBus, ReadTimesOutWhenNothingComes) {
  Pair p;
  EXPECT_EQ(p.b.Read(milliseconds(0)).status, ReadStatus::kTimeout);
  EXPECT_EQ(p.b.Read(milliseconds(20)).status, ReadStatus::kTimeout);
}

TEST(CannelloniBus, BatchingSendsOneDatagramForSeveralFrames) {
  CannelloniOptions batched = Loopback();
  batched.max_frames_per_datagram = 3;
  Pair p(batched);
  EXPECT_EQ(p.a.Write(Frame(0x10, false, 8, 0)), WriteStatus::kOk);
  EXPECT_EQ(p.a.Write(Frame(0x11, false, 8, 0)), WriteStatus::kOk);
  EXPECT_EQ(p.a.pending_frames(), 2u);
  EXPECT_EQ(p.b.Read(milliseconds(20)).status, ReadStatus::kTimeout);  // still held back
  EXPECT_EQ(p.a.Write(Frame(0x12, false, 8, 0)), WriteStatus::kOk);    // third fills it
  for (uint32_t id = 0x10; id <= 0x12; ++id) {
    const ReadResult r = p.b.Read(milliseconds(1000));
    ASSERT_EQ(r.status, ReadStatus::kFrame);
    EXPECT_EQ(r.frame.id, id);
  }
  EXPECT_EQ(p.b.cannelloni_stats().datagrams_received, 1u);
  EXPECT_EQ(p.a.Write(Frame(0x13, false, 1, 0)), WriteStatus::kOk);
  EXPECT_EQ(p.a.Flush(), WriteStatus::kOk);  // a partial batch on demand
  EXPECT_EQ(p.b.Read(milliseconds(1000)).frame.id, 0x13u);
  EXPECT_EQ(p.a.cannelloni_stats().datagrams_sent, 2u);
}

TEST(CannelloniBus, FullDatagramIsSentBeforeTheFrameThatWouldNotFit) {
  CannelloniOptions small = Loopback();
  small.max_frames_per_datagram = 10;
  small.max_datagram_bytes = 5 + 2 * 13;  // two 8-byte frames
  UdpPeer peer;
  CannelloniBus bus(small);
  bus.Open();
  bus.SetRemote("127.0.0.1", peer.port());
  for (int i = 0; i < 3; ++i) bus.Write(Frame(0x100 + i, false, 8, 0));
  const std::vector<uint8_t> first = peer.Receive();
  ASSERT_EQ(first.size(), 31u);
  EXPECT_EQ(first[4], 2);  // count
  EXPECT_EQ(bus.pending_frames(), 1u);
  bus.Flush();
  const std::vector<uint8_t> second = peer.Receive();
  ASSERT_EQ(second.size(), 18u);
  EXPECT_EQ(second[2], static_cast<uint8_t>(first[2] + 1));  // sequence number counts datagrams
}

TEST(CannelloniBus, CloseSendsWhatIsStillBatched) {
  CannelloniOptions batched = Loopback();
  batched.max_frames_per_datagram = 8;
  UdpPeer peer;
  CannelloniBus bus(batched);
  bus.Open();
  bus.SetRemote("127.0.0.1", peer.port());
  bus.Write(Frame(0x321, false, 2, 0xA0));
  bus.Close();
  const std::vector<uint8_t> d = peer.Receive();
  const std::vector<uint8_t> expected = {0x02, 0x00, 0x00, 0x00, 0x01, 0x00,
                                         0x00, 0x03, 0x21, 0x02, 0xA0, 0xA1};
  EXPECT_EQ(d, expected);
}

TEST(CannelloniBus, MalformedDatagramsAreCountedWithTheirReasonAndDropped) {
  UdpPeer peer;
  CannelloniBus bus(Loopback());
  bus.Open();
  bus.SetRemote("127.0.0.1", peer.port());
  peer.SendTo(bus.bound_port(), {0x02, 0x00});                    // short header
  peer.SendTo(bus.bound_port(), {0x01, 0x00, 0x00, 0x00, 0x00});  // version 1
  peer.SendTo(bus.bound_port(),
              {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x0C});  // len 12
  peer.SendTo(bus.bound_port(),
              {0x02, 0x00, 0x03, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x01, 0x99});  // good
  const ReadResult r = bus.Read(milliseconds(1000));
  ASSERT_EQ(r.status, ReadStatus::kFrame);
  EXPECT_EQ(r.frame.id, 0x123u);
  EXPECT_EQ(r.frame.data[0], 0x99);
  const CannelloniStats& s = bus.cannelloni_stats();
  EXPECT_EQ(s.datagrams_malformed, 3u);
  EXPECT_EQ(s.malformed_by_reason[static_cast<int>(cannelloni::DecodeError::kShortHeader)], 1u);
  EXPECT_EQ(s.malformed_by_reason[static_cast<int>(cannelloni::DecodeError::kWrongVersion)], 1u);
  EXPECT_EQ(s.malformed_by_reason[static_cast<int>(cannelloni::DecodeError::kLengthTooLong)], 1u);
  EXPECT_NE(bus.last_reject().find("length_too_long"), std::string::npos) << bus.last_reject();
  EXPECT_EQ(bus.stats().frames_read, 1u);
}

TEST(CannelloniBus, DatagramsFromAStrangerAreRejected) {
  UdpPeer remote, stranger;
  CannelloniBus bus(Loopback());
  bus.Open();
  bus.SetRemote("127.0.0.1", remote.port());
  const std::vector<uint8_t> frame = {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x42, 0x00};
  stranger.SendTo(bus.bound_port(), frame);
  EXPECT_EQ(bus.Read(milliseconds(50)).status, ReadStatus::kTimeout);
  EXPECT_EQ(bus.cannelloni_stats().datagrams_foreign, 1u);
  EXPECT_NE(bus.last_reject().find("not the remote"), std::string::npos);
  remote.SendTo(bus.bound_port(), frame);
  EXPECT_EQ(bus.Read(milliseconds(1000)).frame.id, 0x42u);
}

TEST(CannelloniBus, AnySourceModeAcceptsStrangers) {
  UdpPeer stranger;
  CannelloniOptions o = Loopback();
  o.accept_any_source = true;
  CannelloniBus bus(o);
  bus.Open();
  stranger.SendTo(bus.bound_port(), {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x42, 0x00});
  EXPECT_EQ(bus.Read(milliseconds(1000)).status, ReadStatus::kFrame);
}

TEST(CannelloniBus, ErrorFrameFromTheGatewayIsABusErrorReport) {
  UdpPeer gateway;
  CannelloniBus bus(Loopback());
  bus.Open();
  bus.SetRemote("127.0.0.1", gateway.port());
  const uint32_t id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;  // 0x20000040
  gateway.SendTo(bus.bound_port(), {0x02, 0x00, 0x00, 0x00, 0x01, static_cast<uint8_t>(id >> 24),
                                    static_cast<uint8_t>(id >> 16), static_cast<uint8_t>(id >> 8),
                                    static_cast<uint8_t>(id), 0x08, 0, 0, 0, 0, 0, 0, 0, 0});
  const ReadResult r = bus.Read(milliseconds(1000));
  ASSERT_EQ(r.status, ReadStatus::kBusError);
  EXPECT_TRUE(r.error.bus_off);
  EXPECT_EQ(bus.stats().error_frames, 1u);
  EXPECT_EQ(bus.stats().bus_off_events, 1u);
  EXPECT_TRUE(bus.stats().bus_off);
}

TEST(CannelloniBus, FiltersAndCanFdFramesAreDroppedAndCounted) {
  UdpPeer gateway;
  CannelloniBus bus(Loopback());
  bus.Open();
  bus.SetRemote("127.0.0.1", gateway.port());
  bus.SetFilters({{0x100, 0x7F0, false}});
  gateway.SendTo(bus.bound_port(), {0x02, 0x00, 0x00, 0x00, 0x03,     0x00, 0x00,
                                    0x02, 0x05, 0x00,  // 0x205: filtered
                                    0x00, 0x00, 0x01, 0x05, 0x80 | 1, 0x00, 0xAB,  // FD: dropped
                                    0x00, 0x00, 0x01, 0x05, 0x01,     0xCD});      // 0x105: passes
  const ReadResult r = bus.Read(milliseconds(1000));
  ASSERT_EQ(r.status, ReadStatus::kFrame);
  EXPECT_EQ(r.frame.id, 0x105u);
  EXPECT_EQ(r.frame.data[0], 0xCD);
  EXPECT_EQ(bus.cannelloni_stats().frames_filtered, 1u);
  EXPECT_EQ(bus.cannelloni_stats().canfd_frames_dropped, 1u);
}

TEST(CannelloniBus, SequenceBreaksAreCounted) {
  UdpPeer gateway;
  CannelloniBus bus(Loopback());
  bus.Open();
  bus.SetRemote("127.0.0.1", gateway.port());
  for (uint8_t seq : {0xFE, 0xFF, 0x00, 0x02}) {  // wraps at 255 cleanly, then skips 1
    gateway.SendTo(bus.bound_port(), {0x02, 0x00, seq, 0x00, 0x01, 0x00, 0x00, 0x00, seq, 0x00});
    ASSERT_EQ(bus.Read(milliseconds(1000)).status, ReadStatus::kFrame);
  }
  EXPECT_EQ(bus.cannelloni_stats().sequence_breaks, 1u);
}

TEST(CannelloniBus, ClosedBusReportsErrorsInsteadOfCrashing) {
  CannelloniBus bus(Loopback());
  EXPECT_EQ(bus.Write(Frame(1, false, 1, 0)), WriteStatus::kError);
  const ReadResult r = bus.Read(milliseconds(10));
  EXPECT_EQ(r.status, ReadStatus::kIoError);
  EXPECT_EQ(r.error_number, EBADF);
  bus.Open();
  EXPECT_EQ(bus.Write(Frame(0x800, false, 1, 0)), WriteStatus::kError);  // not 11-bit
}

TEST(CannelloniBus, BadOptionsAndBindFailuresNameWhatIsWrong) {
  CannelloniOptions o = Loopback();
  o.remote_address = "localhost";
  try {
    CannelloniBus bus(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("remote_address 'localhost'"), std::string::npos);
  }
  o = Loopback();
  o.remote_port = 0;
  EXPECT_THROW(CannelloniBus{o}, std::invalid_argument);
  o = Loopback();
  o.max_frames_per_datagram = 0;
  EXPECT_THROW(CannelloniBus{o}, std::invalid_argument);
  o = Loopback();
  o.max_datagram_bytes = 10;
  EXPECT_THROW(CannelloniBus{o}, std::invalid_argument);

  UdpPeer taken;
  o = Loopback();
  o.local_port = taken.port();
  CannelloniBus clash(o);
  try {
    clash.Open();
    FAIL() << "bound a port already in use";
  } catch (const CanBusError& e) {
    EXPECT_NE(std::string(e.what()).find("bind 127.0.0.1:" + std::to_string(taken.port())),
              std::string::npos)
        << e.what();
  }
}

}  // namespace cannelloni_bus_test
}  // namespace hgv::can
