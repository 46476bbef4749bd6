// The compact log: exact bytes of a record, round trip through a file, and every way a file can
// be wrong named in the error.

#include "hgv/realtime/latency_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hgv::realtime {
namespace latency_log_test {

std::string TempPath(const std::string& tag) {
  return ::testing::TempDir() + "latlog_" + tag + "_" + std::to_string(getpid()) + ".bin";
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadLatencyLog(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LatencyLog, RecordBytesAreLittleEndianAsDocumented) {
  uint8_t b[kLatencyRecordBytes];
  EncodeLatencyRecord({0x01020304u, LatencyEvent::kCanCommandSent, 9, 0x1122334455667788LL}, b);
  const uint8_t expected[16] = {0x04, 0x03, 0x02, 0x01, 5,    9,    0,    0,
                                0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11};
  for (int i = 0; i < 16; ++i) EXPECT_EQ(b[i], expected[i]) << "byte " << i;
  const LatencyRecord r = DecodeLatencyRecord(b);
  EXPECT_EQ(r.step, 0x01020304u);
  EXPECT_EQ(r.event, LatencyEvent::kCanCommandSent);
  EXPECT_EQ(r.source, 9);
  EXPECT_EQ(r.t_ns, 0x1122334455667788LL);
}

TEST(LatencyLog, WriteThenReadGivesTheSameRecords) {
  const std::string path = TempPath("rt");
  {
    LatencyLogWriter w(path, 3, 7);  // 7-record buffer: several flushes plus a partial one
    for (uint32_t s = 0; s < 100; ++s) {
      w.Mark(s, static_cast<LatencyEvent>(s % kLatencyEventCount), -5 + 1000 * int64_t{s});
    }
    EXPECT_EQ(w.records_written(), 100u);
  }
  const std::vector<LatencyRecord> r = ReadLatencyLog(path);
  ASSERT_EQ(r.size(), 100u);
  for (uint32_t s = 0; s < 100; ++s) {
    EXPECT_EQ(r[s].step, s);
    EXPECT_EQ(EventIndex(r[s].event), static_cast<int>(s % kLatencyEventCount));
    EXPECT_EQ(r[s].source, 3);
    EXPECT_EQ(r[s].t_ns, -5 + 1000 * int64_t{s});
  }
  std::remove(path.c_str());
}

TEST(LatencyLog, BadFilesAreRejectedWithTheReason) {
  const std::string path = TempPath("bad");
  EXPECT_NE(ErrorOf(path + ".missing").find("cannot open"), std::string::npos);
  { std::ofstream(path, std::ios::binary) << "HGVLAT"; }
  EXPECT_NE(ErrorOf(path).find("shorter than"), std::string::npos);
  { std::ofstream(path, std::ios::binary) << "NOTALOG!12345678"; }
  EXPECT_NE(ErrorOf(path).find("bad magic"), std::string::npos);
  {
    LatencyLogWriter w(path, 0);
    w.Mark(1, LatencyEvent::kPlantPublishesMeasurements, 5);
  }
  { std::ofstream(path, std::ios::binary | std::ios::app) << "xyz"; }
  const std::string partial = ErrorOf(path);
  EXPECT_NE(partial.find("partial record"), std::string::npos) << partial;
  EXPECT_NE(partial.find(path), std::string::npos) << partial;
  {
    LatencyLogWriter w(path, 0);
    w.Mark(1, static_cast<LatencyEvent>(42), 5);
  }
  EXPECT_NE(ErrorOf(path).find("event id 42"), std::string::npos);
  std::remove(path.c_str());
}

TEST(LatencyLog, UnwritablePathThrowsNamingIt) {
  try {
    LatencyLogWriter w("/nonexistent-dir/x.bin", 0);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.bin"), std::string::npos);
  }
}

}  // namespace latency_log_test
}  // namespace hgv::realtime
