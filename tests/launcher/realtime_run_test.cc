// Short real-time runs of the whole bench on this host (hil_launcher on config/paper-realtime.yaml
// cut to a few seconds, cannelloni CAN over UDP): the run folder gets latency.json with every hop
// and deadline counts consistent with its cycles; a controller slowed by the config knob shows up
// as deadline misses and in the controller's hop, not elsewhere. Nothing here depends on how fast
// the machine is: the slowed step is longer than a period by construction, and hops are compared
// with the same hops of the unslowed run of the same test binary, by ratio.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/launcher_harness.h"

namespace realtime_run_test {

namespace fs = std::filesystem;

const std::string kSource = HGV_SOURCE_DIR;
constexpr double kSeconds = 2.5;
constexpr double kSlowUs = 3000.0;  // three periods at 1 kHz: every slowed step misses

// The real-time paper scenario, kSeconds long, one controller, optionally a slowed controller.
std::string WriteConfig(const std::string& dir, bool slow) {
  YAML::Node root;  // only the differences: the file extends paper-realtime.yaml
  root["extends"] = kSource + "/config/paper-realtime.yaml";
  root["scenario"]["duration_s"] = kSeconds;
  YAML::Node controllers(YAML::NodeType::Sequence);
  controllers.push_back("proposed");
  root["controllers"] = controllers;
  root["bench"]["dds"]["qos_profiles"] = kSource + "/config/qos/hgv_qos.xml";
  root["bench"]["can"]["mapping"] = kSource + "/config/can/emulated_servos.yaml";
  root["bench"]["realtime"]["grace_s"] = 0.3;
  if (slow) {
    root["bench"]["realtime"]["controller"]["slow_every"] = 1;
    root["bench"]["realtime"]["controller"]["slow_us"] = kSlowUs;
  }
  fs::create_directories(dir);
  const std::string path = dir + "/config_in.yaml";
  YAML::Emitter e;
  e << root;
  std::ofstream(path) << e.c_str() << "\n";
  return path;
}

nlohmann::json RunBench(const std::string& name, bool slow) {
  const std::string dir = ::testing::TempDir() + "/realtime_run_" + name;
  fs::remove_all(dir);
  const std::string config = WriteConfig(dir, slow);
  const std::string out = dir + "/run";
  const hgv::test::LauncherRun run = hgv::test::RunLauncher(config, out);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const std::string latency = hgv::test::ReadText(out + "/latency.json");
  EXPECT_FALSE(latency.empty()) << out << "/latency.json missing; see " << out << ".log";
  if (latency.empty()) return nlohmann::json::object();
  return nlohmann::json::parse(latency);
}

class RealtimeRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { plain_ = new nlohmann::json(RunBench("plain", false)); }
  static void TearDownTestSuite() { delete plain_; }
  static nlohmann::json* plain_;
};
nlohmann::json* RealtimeRun::plain_ = nullptr;

const char* kHops[] = {"plant_publishes_measurements",    "controller_receives_measurements",
                       "controller_publishes_command",    "bridge_receives_command",
                       "can_command_sent",                "servo_receives_command",
                       "servo_sends_feedback",            "bridge_receives_feedback",
                       "bridge_publishes_feedback",       "plant_receives_feedback"};

TEST_F(RealtimeRun, ReportsEveryHopAndDeadlineMissesConsistentWithItsCycles) {
  const nlohmann::json& j = *plain_;
  ASSERT_TRUE(j.contains("deadline_misses")) << j.dump(1);
  ASSERT_TRUE(j.contains("cycles"));
  const uint64_t cycles = j["cycles"], misses = j["deadline_misses"];
  const uint64_t overruns = j["overruns"], missed = j["missed_releases"];
  const uint64_t run = j["cycles_run"];
  EXPECT_EQ(misses, overruns + missed);
  EXPECT_EQ(cycles, run + missed);  // every release after the grace period is run or missed
  EXPECT_LE(misses, cycles);
  EXPECT_NEAR(j["deadline_miss_rate"].get<double>(),
              cycles ? static_cast<double>(misses) / static_cast<double>(cycles) : 0.0, 1e-12);
  // The plant ran every step of the scenario: the cycles after grace are all but the first 0.3 s.
  const uint64_t steps = static_cast<uint64_t>(kSeconds * 1000.0 + 0.5);
  EXPECT_EQ(run + j["grace"]["cycles_run"].get<uint64_t>(), steps);
  for (const char* hop : kHops) {
    ASSERT_TRUE(j["hops"].contains(hop)) << hop;
    EXPECT_GT(j["hops"][hop]["count"].get<uint64_t>(), steps / 2) << hop;
    for (const char* key : {"count", "min", "p50", "p90", "p99", "p99_9", "max"}) {
      EXPECT_TRUE(j["hops"][hop].contains(key)) << hop << "." << key;
    }
  }
  EXPECT_GT(j["loop_us"]["count"].get<uint64_t>(), steps / 2);
  EXPECT_EQ(j["can_backend"].get<std::string>().rfind("cannelloni", 0), 0u) << j["can_backend"];
}

TEST_F(RealtimeRun, SlowedControllerShowsAsMissesAndInTheControllerHop) {
  const nlohmann::json slow = RunBench("slow", true);
  const nlohmann::json& plain = *plain_;
  ASSERT_TRUE(slow.contains("hops"));
  // Every slowed step takes three periods: each one overruns the plant's cycle.
  const uint64_t run = slow["cycles_run"];
  EXPECT_GE(slow["deadline_misses"].get<uint64_t>(), run);
  EXPECT_GT(slow["deadline_miss_rate"].get<double>(), plain["deadline_miss_rate"].get<double>());
  // The controller's own hop holds the slowness: at least the knob's time at the median ...
  const double slow_ctrl = slow["hops"]["controller_publishes_command"]["p50"];
  const double plain_ctrl = plain["hops"]["controller_publishes_command"]["p50"];
  EXPECT_GE(slow_ctrl, kSlowUs);
  // ... and it grew more than any other hop did, by ratio of medians against the plain run.
  const double ctrl_ratio = slow_ctrl / std::max(plain_ctrl, 1.0);
  // (Not the plant's first hop: it is timed from the scheduled release, which a cycle that
  // starts late is behind by construction.)
  for (const char* hop : kHops) {
    const std::string h = hop;
    if (h == "controller_publishes_command" || h == "plant_publishes_measurements") continue;
    const double r = slow["hops"][hop]["p50"].get<double>() /
                     std::max(plain["hops"][hop]["p50"].get<double>(), 1.0);
    EXPECT_LT(r, ctrl_ratio) << hop << ": " << r << " vs controller " << ctrl_ratio;
  }
}

}  // namespace realtime_run_test
