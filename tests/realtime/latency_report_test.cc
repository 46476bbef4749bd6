// latency.json's shape and units, and its figures against the Python decoder's exact
// nearest-rank statistics of the same log (a second implementation).

#include "hgv/realtime/latency_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "hgv/realtime/latency_log.h"

namespace hgv::realtime {
namespace latency_report_test {

using E = LatencyEvent;

TEST(LatencyJson, HasEveryHopAndLoopInMicroseconds) {
  LatencyRecorder r;
  for (uint64_t s = 0; s < 10; ++s) {
    r.Mark(s, E::kPlantPublishesMeasurements, 1'000'000 * static_cast<int64_t>(s));
    r.Mark(s, E::kControllerReceivesMeasurements, 1'000'000 * static_cast<int64_t>(s) + 2500);
    r.Mark(s, E::kPlantReceivesFeedback, 1'000'000 * static_cast<int64_t>(s) + 400'000);
  }
  r.Finish();
  LoopTiming timing;
  timing.period_ns = 1'000'000;
  timing.stats.releases = 30000;
  timing.stats.cycles_run = 29990;
  timing.stats.overruns = 5;
  timing.stats.missed_releases = 10;
  timing.stats.grace_overruns = 2;
  const nlohmann::json j = LatencyJson(r, timing, {{"can_backend", "cannelloni:x"}});
  for (const char* key : {"count", "min", "p50", "p90", "p99", "p99_9", "max"}) {
    EXPECT_TRUE(j["loop_us"].contains(key)) << key;
    for (int e = 1; e < kLatencyEventCount; ++e) {
      EXPECT_TRUE(j["hops"][std::string(EventName(static_cast<E>(e)))].contains(key)) << key;
    }
  }
  EXPECT_EQ(j["hops"].size(), 10u);
  EXPECT_EQ(j["hops"]["controller_receives_measurements"]["count"], 10);
  EXPECT_DOUBLE_EQ(j["hops"]["controller_receives_measurements"]["p50"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(j["loop_us"]["max"].get<double>(), 400.0);
  EXPECT_EQ(j["hops"]["servo_sends_feedback"]["count"], 0);
  EXPECT_EQ(j["cycles"], 30000);
  EXPECT_EQ(j["deadline_misses"], 15);
  EXPECT_DOUBLE_EQ(j["deadline_miss_rate"].get<double>(), 15.0 / 30000.0);
  EXPECT_EQ(j["grace"]["overruns"], 2);
  EXPECT_DOUBLE_EQ(j["period_us"].get<double>(), 1000.0);
  EXPECT_EQ(j["can_backend"], "cannelloni:x");
}

TEST(LatencySummary, TableNamesEveryHopAndTheMisses) {
  LatencyRecorder r;
  r.Mark(0, E::kPlantPublishesMeasurements, 0);
  r.Mark(0, E::kPlantReceivesFeedback, 1000);
  r.Finish();
  LoopTiming timing;
  timing.period_ns = 1'000'000;
  timing.stats.releases = 100;
  timing.stats.overruns = 1;
  std::ostringstream os;
  PrintLatencySummary(os, r, timing);
  const std::string out = os.str();
  for (int e = 1; e < kLatencyEventCount; ++e) {
    EXPECT_NE(out.find(std::string(EventName(static_cast<E>(e)))), std::string::npos);
  }
  EXPECT_NE(out.find("deadline misses 1 (1.0000 %"), std::string::npos) << out;
}

TEST(HistogramDump, BucketsSumToTheCount) {
  LatencyRecorder r;
  for (uint64_t s = 0; s < 50; ++s) {
    r.Mark(s, E::kPlantPublishesMeasurements, 0);
    r.Mark(s, E::kPlantReceivesFeedback, 1000 + 37 * static_cast<int64_t>(s));
  }
  r.Finish();
  const nlohmann::json d = HistogramDump(r);
  uint64_t total = 0;
  for (const auto& row : d["loop"]) {
    EXPECT_LE(row[0].get<int64_t>(), row[1].get<int64_t>());
    total += row[2].get<uint64_t>();
  }
  EXPECT_EQ(total, 50u);
}

TEST(LatencyJson, AgreesWithThePythonDecoderOfTheSameLog) {
  const std::string dir = ::testing::TempDir();
  const std::string log_a = dir + "py_a_" + std::to_string(getpid()) + ".bin";
  const std::string log_b = dir + "py_b_" + std::to_string(getpid()) + ".bin";
  const std::string out = dir + "py_" + std::to_string(getpid()) + ".json";
  LatencyRecorder r;
  {
    LatencyLogWriter a(log_a, 0), b(log_b, 1);
    std::mt19937 rng(7);
    std::lognormal_distribution<double> hop_ns(std::log(20000.0), 0.6);
    for (uint32_t s = 0; s < 5000; ++s) {
      int64_t t = 1'000'000LL * s;
      for (int e = 0; e < kLatencyEventCount; ++e) {
        if (e > 0) t += static_cast<int64_t>(hop_ns(rng));
        (e <= 1 || e == 10 ? a : b).Mark(s, static_cast<E>(e), t);
        r.Mark(s, static_cast<E>(e), t);
      }
    }
  }
  r.Finish();
  const std::string cmd = std::string("/usr/bin/python3 ") + HGV_LATENCY_SCRIPT + " stats " +
                          log_a + " " + log_b + " --json " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  nlohmann::json py;
  std::ifstream(out) >> py;
  const nlohmann::json cc = LatencyJson(r, std::nullopt);
  auto check = [](const nlohmann::json& a, const nlohmann::json& b, const std::string& what) {
    EXPECT_EQ(a["count"], b["count"]) << what;
    EXPECT_DOUBLE_EQ(a["min"].get<double>(), b["min"].get<double>()) << what;
    EXPECT_DOUBLE_EQ(a["max"].get<double>(), b["max"].get<double>()) << what;
    for (const char* p : {"p50", "p90", "p99", "p99_9"}) {
      const double exact = b[p].get<double>();
      EXPECT_LE(std::abs(a[p].get<double>() - exact), exact / 256.0) << what << " " << p;
    }
  };
  check(cc["loop_us"], py["loop_us"], "loop");
  for (int e = 1; e < kLatencyEventCount; ++e) {
    const std::string name(EventName(static_cast<E>(e)));
    check(cc["hops"][name], py["hops"][name], name);
  }
  std::remove(log_a.c_str());
  std::remove(log_b.c_str());
  std::remove(out.c_str());
}

}  // namespace latency_report_test
}  // namespace hgv::realtime
