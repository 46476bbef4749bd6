// The candump -L recording decorator: lines in can-utils' exact format (lib.c sprint_canframe,
// worked out by hand below), and a recorded exchange on the in-memory bus.

#include "hgv/can/candump_log_bus.h"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "hgv/can/memory_bus.h"

namespace hgv::can {
namespace candump_log_test {

std::string Line(int64_t t_ns, uint32_t raw_id, bool ext, bool rtr, uint8_t dlc,
                 std::vector<uint8_t> data) {
  data.resize(8);
  char buf[kCandumpLineMax];
  const size_t n = FormatCandumpLine(t_ns, "can0", raw_id, ext, rtr, dlc, data.data(), buf);
  return std::string(buf, n);
}

TEST(CandumpLine, MatchesCanUtilsFormat) {
  const int64_t t = 1700000000'123456'789LL;  // ns: the line shows whole microseconds
  EXPECT_EQ(Line(t, 0x123, false, false, 3, {0xDE, 0xAD, 0xBE}),
            "(1700000000.123456) can0 123#DEADBE\n");
  EXPECT_EQ(Line(t, 0x005, false, false, 0, {}), "(1700000000.123456) can0 005#\n");
  EXPECT_EQ(Line(t, CAN_EFF_FLAG | 0x1ABCDEF0, true, false, 2, {0x01, 0xF0}),
            "(1700000000.123456) can0 1ABCDEF0#01F0\n");
  EXPECT_EQ(Line(t, CAN_RTR_FLAG | 0x7FF, false, true, 4, {}), "(1700000000.123456) can0 7FF#R4\n");
  EXPECT_EQ(Line(t, CAN_RTR_FLAG | 0x7FF, false, true, 0, {}), "(1700000000.123456) can0 7FF#R\n");
  EXPECT_EQ(Line(t, CAN_ERR_FLAG | CAN_ERR_BUSOFF, true, false, 8, {}),
            "(1700000000.123456) can0 20000040#0000000000000000\n");
  EXPECT_EQ(Line(5'000'000'000LL, 0x1, false, false, 1, {0xAB}),
            "(0000000005.000000) can0 001#AB\n");
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

double Stamp(const std::string& line) {
  return std::stod(line.substr(1, line.find(')') - 1));
}

TEST(CandumpLogBus, RecordsWritesReadsAndErrorFrames) {
  const std::string path = ::testing::TempDir() + "candump_" + std::to_string(getpid()) + ".log";
  ManualClock clock;
  MemoryBusHub hub(&clock);
  std::unique_ptr<MemoryBus> peer = hub.Attach("servo");
  CandumpLogBus bus(hub.Attach("bridge"), path, "vcan0");
  bus.Open();
  peer->Open();
  CanFrame cmd;
  cmd.id = 0x110;
  cmd.dlc = 2;
  cmd.data = {0x12, 0x34};
  ASSERT_EQ(bus.Write(cmd), WriteStatus::kOk);
  clock.Advance(std::chrono::microseconds(1500));
  CanFrame fb;
  fb.id = 0x18FF0010;
  fb.extended = true;
  fb.dlc = 1;
  fb.data = {0x99};
  ASSERT_EQ(peer->Write(fb), WriteStatus::kOk);
  ASSERT_EQ(bus.Read(std::chrono::milliseconds(0)).status, ReadStatus::kFrame);
  BusErrorReport err;
  err.error_class = CAN_ERR_BUSOFF;
  hub.InjectError(err);
  ASSERT_EQ(bus.Read(std::chrono::milliseconds(0)).status, ReadStatus::kBusError);
  bus.Close();
  EXPECT_EQ(bus.lines_written(), 3u);
  const std::vector<std::string> lines = ReadLines(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[0].find(") vcan0 110#1234"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find(") vcan0 18FF0010#99"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find(") vcan0 20000040#"), std::string::npos) << lines[2];
  EXPECT_NEAR(Stamp(lines[1]) - Stamp(lines[0]), 0.0015, 2e-6);  // the receive stamp, moved
  EXPECT_EQ(bus.stats().frames_written, 1u);
  std::remove(path.c_str());
}

TEST(CandumpLogBus, CanUtilsParsesTheLog) {
  // log2long (can-utils) reads the log with can-utils' own parser: a second implementation.
  const std::string dir = ::testing::TempDir() + "candump2_" + std::to_string(getpid());
  const std::string path = dir + ".log";
  ManualClock clock;
  MemoryBusHub hub(&clock);
  {
    CandumpLogBus bus(hub.Attach("bridge"), path, "can0");
    bus.Open();
    CanFrame a;
    a.id = 0x123;
    a.dlc = 8;
    a.data = {1, 2, 3, 4, 5, 6, 7, 8};
    CanFrame b;
    b.id = 0x1FFFFFFF;
    b.extended = true;
    b.dlc = 0;
    CanFrame c;
    c.id = 0x42;
    c.rtr = true;
    c.dlc = 3;
    for (const CanFrame& f : {a, b, c}) ASSERT_EQ(bus.Write(f), WriteStatus::kOk);
  }
  const std::string out = dir + ".long";
  ASSERT_EQ(std::system(("/usr/bin/log2long < " + path + " > " + out).c_str()), 0);
  const std::vector<std::string> lines = ReadLines(out);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[0].find("can0       123   [8]  01 02 03 04 05 06 07 08"), std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("can0  1FFFFFFF   [0]"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("042   [3]  remote request"), std::string::npos) << lines[2];
  std::remove(path.c_str());
  std::remove(out.c_str());
}

TEST(CandumpLogBus, RefusesBadLabelsAndPaths) {
  MemoryBusHub hub;
  EXPECT_THROW(CandumpLogBus(hub.Attach("a"), "/tmp/x.log", "can 0"), CanBusError);
  EXPECT_THROW(CandumpLogBus(hub.Attach("b"), "/tmp/x.log", ""), CanBusError);
  CandumpLogBus bus(hub.Attach("c"), "/nonexistent-dir/x.log", "can0");
  try {
    bus.Open();
    FAIL() << "opened a log in a missing directory";
  } catch (const CanBusError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.log"), std::string::npos);
  }
}

}  // namespace candump_log_test
}  // namespace hgv::can
