// The launcher's merge of a run's latency logs (bench/report/run_latency.h) on hand-made logs:
// hops and loop are the differences written into them, the deadline counts are the plant's
// scheduler figures summed over the runs, and both runs' steps (each from 0) are kept apart.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hgv/realtime/latency_log.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/rt_stats.h"
#include "hgv/report/run_latency.h"
#include "support/files.h"

namespace hgv::latency {
namespace run_latency_test {

namespace fs = std::filesystem;
using realtime::LatencyEvent;

// Offsets from the release, in us, of each event 0..10 of every step.
constexpr int64_t kOffsetUs[11] = {0, 10, 60, 90, 140, 150, 200, 215, 265, 275, 330};

// controller_ahead_us: the controller's clock reads that much later than the plant's (another
// host's clock).
void WriteLogs(const std::string& dir, const std::string& tag, int steps, int64_t slow_extra_us,
               int64_t controller_ahead_us = 0) {
  realtime::LatencyLogWriter plant(dir + "/latency_plant_" + tag + ".lat", 0);
  realtime::LatencyLogWriter controller(dir + "/latency_controller_" + tag + ".lat", 1);
  for (int k = 0; k < steps; ++k) {
    const int64_t t0 = 1'000'000'000LL + k * 1'000'000LL;
    for (int e = 0; e < 11; ++e) {
      // The controller's step (event 3) is slower by slow_extra_us, and everything after it.
      const int64_t us = kOffsetUs[e] + (e >= 3 ? slow_extra_us : 0);
      const bool on_controller = e == 2 || e == 3;
      auto& w = on_controller ? controller : plant;
      w.Mark(static_cast<uint32_t>(k), static_cast<LatencyEvent>(e),
             t0 + (us + (on_controller ? controller_ahead_us : 0)) * 1000);
    }
  }
}

void WriteStats(const std::string& path, uint64_t releases, uint64_t overruns, uint64_t missed) {
  nlohmann::json s = {{"period_ns", 1'000'000},
                      {"grace_ns", 0},
                      {"releases", releases},
                      {"cycles_run", releases - missed},
                      {"overruns", overruns},
                      {"missed_releases", missed},
                      {"grace_cycles_run", 5},
                      {"grace_overruns", 1},
                      {"grace_missed_releases", 0},
                      {"wake_lateness_buckets", nlohmann::json::array({{5000, 5000, 10}})}};
  std::ofstream(path) << nlohmann::json{{"participant", "plant"}, {"scheduler", s}}.dump();
}

TEST(RunLatency, HopsLoopAndDeadlinesFromTheLogsAndTheSchedulerFigures) {
  const std::string dir = ::testing::TempDir() + "/run_latency_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteLogs(dir, "proposed", 200, 0);
  WriteLogs(dir, "baseline", 100, 100);
  WriteStats(dir + "/rt_plant_proposed.json", 1000, 3, 2);
  WriteStats(dir + "/rt_plant_baseline.json", 500, 1, 0);
  std::vector<RunLatencyFiles> runs;
  for (const std::string tag : {"proposed", "baseline"}) {
    runs.push_back({tag,
                    {dir + "/latency_plant_" + tag + ".lat",
                     dir + "/latency_controller_" + tag + ".lat", dir + "/absent.lat"},
                    dir + "/rt_plant_" + tag + ".json",
                    {},
                    {}});
  }
  RunLatencyOptions o;
  o.out_dir = dir;
  o.extra = {{"can_backend", "cannelloni local=127.0.0.1:1,remote=127.0.0.1:2"}};
  std::ostringstream table;
  const nlohmann::json j = WriteRunLatency(runs, o, table);

  // Loop: 330 - 10 = 320 us (proposed, 200 steps), 420 us (baseline, 100 steps).
  EXPECT_EQ(j["loop_us"]["count"], 300);
  EXPECT_NEAR(j["loop_us"]["min"].get<double>(), 320.0, 1e-9);
  EXPECT_NEAR(j["loop_us"]["max"].get<double>(), 420.0, 1e-9);
  EXPECT_NEAR(j["loop_us"]["p50"].get<double>(), 320.0, 320.0 * 0.004);
  // The controller step: 30 us, or 130 us slowed.
  EXPECT_NEAR(j["runs"]["proposed"]["hops"]["controller_publishes_command"]["p50"].get<double>(),
              30.0, 30.0 * 0.004);
  EXPECT_NEAR(j["runs"]["baseline"]["hops"]["controller_publishes_command"]["p50"].get<double>(),
              130.0, 130.0 * 0.004);
  // Unslowed hops are the same in both runs: the CAN command frame 200 - 150 = 50 us.
  EXPECT_NEAR(j["runs"]["baseline"]["hops"]["servo_receives_command"]["max"].get<double>(), 50.0,
              1e-9);
  EXPECT_EQ(j["hops"]["plant_receives_feedback"]["count"], 300);
  // Deadlines: the sums of the plant's figures.
  EXPECT_EQ(j["cycles"], 1500);
  EXPECT_EQ(j["deadline_misses"], 3 + 2 + 1);
  EXPECT_NEAR(j["deadline_miss_rate"].get<double>(), 6.0 / 1500.0, 1e-12);
  EXPECT_EQ(j["runs"]["proposed"]["deadline_misses"], 5);
  EXPECT_EQ(j["grace"]["overruns"], 2);
  EXPECT_EQ(j["can_backend"], o.extra["can_backend"]);
  // The files the run folder gets.
  EXPECT_TRUE(fs::exists(dir + "/latency.json"));
  EXPECT_TRUE(fs::exists(dir + "/latency_hist.json"));
  EXPECT_TRUE(fs::exists(dir + "/latency_proposed.json"));
  EXPECT_NE(table.str().find("controller_publishes_command"), std::string::npos) << table.str();
}

TEST(RunLatency, MissesAreSplitAndEachParticipantsSetUpAsItWasGotIsReported) {
  const std::string dir = ::testing::TempDir() + "/run_latency_setup_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteLogs(dir, "proposed", 50, 0);
  const std::string plant = dir + "/rt_plant_proposed.json";
  WriteStats(plant, 1000, 3, 2);
  nlohmann::json p = nlohmann::json::parse(test::ReadText(plant));
  p["setup"] = {{"summary", "memory locked, SCHED_FIFO 80, CPUs {1}"}};
  std::ofstream(plant) << p.dump();
  const std::string servo = dir + "/rt_servo_emulator_proposed.json";
  const std::string refused =
      "memory locked, default scheduler, any CPU; warning: SCHED_FIFO priority 80 refused";
  std::ofstream(servo) << nlohmann::json{{"participant", "servo_emulator"},
                                         {"setup", {{"summary", refused}}}}
                              .dump();
  RunLatencyOptions o;
  o.out_dir = dir;
  std::ostringstream table;
  const nlohmann::json j = WriteRunLatency({{"proposed",
                                             {dir + "/latency_plant_proposed.lat"},
                                             plant,
                                             {servo, dir + "/absent.json"},
                                             {}}},
                                           o, table);
  EXPECT_EQ(j["overruns"], 3);
  EXPECT_EQ(j["missed_releases"], 2);
  EXPECT_EQ(j["deadline_misses"], 5);
  EXPECT_EQ(j["realtime_setup"]["plant"], "memory locked, SCHED_FIFO 80, CPUs {1}");
  EXPECT_EQ(j["realtime_setup"]["servo_emulator"], refused);
  EXPECT_EQ(j["runs"]["proposed"]["realtime_setup"], j["realtime_setup"]);
}

TEST(RunLatency, WithoutPlantFiguresThereAreHopsButNoDeadlineCounts) {
  const std::string dir = ::testing::TempDir() + "/run_latency_test_nostats";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteLogs(dir, "proposed", 10, 0);
  RunLatencyOptions o;
  o.out_dir = dir;
  std::ostringstream table;
  const nlohmann::json j = WriteRunLatency(
      {{"proposed", {dir + "/latency_plant_proposed.lat"}, dir + "/none.json", {}, {}}}, o, table);
  EXPECT_FALSE(j.contains("deadline_misses"));
  EXPECT_EQ(j["hops"]["plant_publishes_measurements"]["count"], 10);
  EXPECT_EQ(j["loop_us"]["count"], 10);  // both loop ends are the plant's
}

// Across hosts each log's records are shifted back by its host's measured clock offset: a
// controller 7 ms ahead gives the same hops as one on the plant's clock once corrected, and
// hops 7 ms off without the correction.
TEST(RunLatency, EachLogIsCorrectedByItsHostsClockOffset) {
  const std::string dir = ::testing::TempDir() + "/run_latency_test_offsets";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteLogs(dir, "proposed", 10, 0, 7000);
  const std::vector<std::string> logs = {dir + "/latency_plant_proposed.lat",
                                         dir + "/latency_controller_proposed.lat"};
  RunLatencyOptions o;
  o.out_dir = dir;
  std::ostringstream table;
  const nlohmann::json raw =
      WriteRunLatency({{"proposed", logs, dir + "/none.json", {}, {}}}, o, table);
  const nlohmann::json corrected =
      WriteRunLatency({{"proposed", logs, dir + "/none.json", {}, {0, 7'000'000}}}, o, table);
  const std::string hop(realtime::EventName(static_cast<LatencyEvent>(2)));
  // Within the histogram's bucket resolution.
  const double hop_us = kOffsetUs[2] - kOffsetUs[1];
  EXPECT_NEAR(corrected["hops"][hop]["p50"].get<double>(), hop_us, 0.02 * hop_us);
  EXPECT_NEAR(raw["hops"][hop]["p50"].get<double>(), hop_us + 7000, 0.02 * (hop_us + 7000));
  EXPECT_EQ(corrected["loop_us"], raw["loop_us"]);  // both ends are the plant's
}

TEST(SlowKnob, SlowsExactlyTheConfiguredSteps) {
  const SlowKnob knob(4, 1000);
  int slowed = 0;
  for (uint64_t k = 0; k < 20; ++k) {
    const bool s = knob.Apply(k);
    EXPECT_EQ(s, k % 4 == 3) << k;
    slowed += s;
  }
  EXPECT_EQ(slowed, 5);
  EXPECT_FALSE(SlowKnob(0, 1000).Apply(0));
  EXPECT_FALSE(SlowKnob(1, 0).enabled());
  EXPECT_THROW(SlowKnob(1, -1), std::invalid_argument);
}

}  // namespace run_latency_test
}  // namespace hgv::latency
