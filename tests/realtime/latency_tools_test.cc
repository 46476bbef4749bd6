// hgv_latency_report and the PNG script on logs written by two "processes".

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "hgv/realtime/latency_log.h"
#include "support/files.h"

namespace hgv::realtime {
namespace latency_tools_test {

class LatencyTools : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "lattools_" + std::to_string(getpid()) + "/";
    ASSERT_EQ(std::system(("mkdir -p " + dir_).c_str()), 0);
    LatencyLogWriter plant(dir_ + "plant.lat", 0), rest(dir_ + "rest.lat", 1);
    // Step s: every hop 10 us, except bridge_receives_feedback: 100 us on every 10th step.
    for (uint32_t s = 0; s < 1000; ++s) {
      int64_t t = 1'000'000LL * s;
      for (int e = 0; e < kLatencyEventCount; ++e) {
        if (e > 0) t += (e == 8 && s % 10 == 0) ? 100'000 : 10'000;
        (e <= 1 || e == 10 ? plant : rest).Mark(s, static_cast<LatencyEvent>(e), t);
      }
    }
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  static bool IsPng(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    return in && std::string(sig + 1, 3) == "PNG";
  }
  std::string dir_;
};

TEST_F(LatencyTools, ReportMergesTheLogsIntoLatencyJson) {
  const std::string cmd = std::string(HGV_LATENCY_REPORT) + " " + dir_ + "plant.lat " + dir_ +
                          "rest.lat --json " + dir_ + "latency.json --hist " + dir_ +
                          "hist.json > " + dir_ + "table.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  nlohmann::json j;
  std::ifstream(dir_ + "latency.json") >> j;
  // Loop: 9 hops of 10 us = 90 us, or 180 us on every 10th step (100 of 1000).
  EXPECT_EQ(j["loop_us"]["count"], 1000);
  EXPECT_DOUBLE_EQ(j["loop_us"]["min"].get<double>(), 90.0);
  EXPECT_DOUBLE_EQ(j["loop_us"]["max"].get<double>(), 180.0);
  EXPECT_NEAR(j["loop_us"]["p50"].get<double>(), 90.0, 90.0 / 256);    // rank 500
  EXPECT_NEAR(j["loop_us"]["p90"].get<double>(), 90.0, 90.0 / 256);    // rank 900
  EXPECT_NEAR(j["loop_us"]["p99"].get<double>(), 180.0, 180.0 / 256);  // rank 990
  // The slow hop is the one that shows it.
  EXPECT_DOUBLE_EQ(j["hops"]["bridge_receives_feedback"]["max"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(j["hops"]["servo_sends_feedback"]["max"].get<double>(), 10.0);
  const std::string text = test::ReadText(dir_ + "table.txt");
  EXPECT_NE(text.find("bridge_receives_feedback"), std::string::npos);
}

TEST_F(LatencyTools, ScriptDrawsPngFromLogsAndFromTheDump) {
  ASSERT_EQ(std::system((std::string(HGV_LATENCY_REPORT) + " " + dir_ + "plant.lat " + dir_ +
                         "rest.lat --hist " + dir_ + "hist.json > /dev/null")
                            .c_str()),
            0);
  const std::string py = std::string("/usr/bin/python3 ") + HGV_LATENCY_SCRIPT;
  ASSERT_EQ(std::system((py + " plot --out " + dir_ + "a.png --log " + dir_ + "plant.lat " + dir_ +
                         "rest.lat")
                            .c_str()),
            0);
  ASSERT_EQ(
      std::system((py + " plot --out " + dir_ + "b.png --hist " + dir_ + "hist.json").c_str()), 0);
  EXPECT_TRUE(IsPng(dir_ + "a.png"));
  EXPECT_TRUE(IsPng(dir_ + "b.png"));
}

TEST_F(LatencyTools, ReportRejectsABrokenLogNamingIt) {
  std::ofstream(dir_ + "junk.lat") << "not a log at all";
  const std::string cmd =
      std::string(HGV_LATENCY_REPORT) + " " + dir_ + "junk.lat 2> " + dir_ + "err.txt";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  const std::string text = test::ReadText(dir_ + "err.txt");
  EXPECT_NE(text.find("junk.lat"), std::string::npos) << text;
}

}  // namespace latency_tools_test
}  // namespace hgv::realtime
