// A start that stalls is tried again with fresh processes (supervision.start_attempts): the plant
// of the first start is frozen (SIGSTOP) as soon as it exists, so that start can only time out;
// the second start's plant is left alone. The run then completes, equals model-in-the-loop, and
// the record says what happened to the first start and keeps its logs.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "hgv/config/scenario_config.h"
#include "hgv/mil/closed_loop.h"
#include "support/launcher_harness.h"

namespace hgv::launcher {
namespace {

namespace fs = std::filesystem;
using namespace hgv::test;

const std::string kPlantPath = "  actuator_path: plant\n";

std::function<bool(pid_t)> FreezeFirstPlant(pid_t* frozen) {
  return [frozen](pid_t launcher) {
    *frozen = FindChild(launcher, "hil_plant_node");
    if (*frozen <= 0) return false;
    kill(*frozen, SIGSTOP);
    return true;
  };
}

TEST(LauncherStart, AStalledStartIsTriedAgainWithFreshProcessesAndRecorded) {
  const std::string dir = TestDir("start_retry");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(1.0, "[proposed]",
                                 BenchSection(kPlantPath + "  supervision: {start_timeout_s: 4, "
                                                           "start_attempts: 2}\n")));
  pid_t frozen = -1;
  const LauncherRun r = RunLauncher(config, dir + "/out", FreezeFirstPlant(&frozen));
  ASSERT_GT(frozen, 0) << "the plant was never seen";
  EXPECT_NE(kill(frozen, 0), 0) << "the frozen plant outlived the run";
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("start 1 of 2 stalled (not ready within 4"), std::string::npos)
      << r.output;
  const nlohmann::json s =
      nlohmann::json::parse(ReadText(dir + "/out/summary.json"))["controllers"]["proposed"];
  EXPECT_EQ(s["bench"]["start_attempts"], 2) << s.dump(1);
  ASSERT_EQ(s["bench"]["stalled_starts"].size(), 1u);
  EXPECT_NE(s["bench"]["stalled_starts"][0].get<std::string>().find("'plant'"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/out/logs/proposed_start1/plant_proposed.log"));
  EXPECT_TRUE(fs::exists(dir + "/out/logs/plant_proposed.log"));
  // The second start's run is the whole run: as model-in-the-loop, to the bit.
  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(ReadText(config), config);
  bench::RunOptions o = bench::DefaultRunOptions(scenario, bench::ControllerKind::kProposed);
  o.record_history = false;
  const bench::RunResult mil = bench::RunClosedLoop(scenario, o);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(s["sigma_deg"][i].get<double>(), mil.sigma_deg[i]) << i;
  }
}

// Over CAN (cannelloni, the servo emulator records the bus itself) the stalled start's bus
// record is kept beside its logs: the next start writes a new one in the run folder.
TEST(LauncherStart, AStalledStartKeepsItsBusRecord) {
  const std::string dir = TestDir("start_retry_can");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(0.2, "[proposed]",
                                 BenchSection("    backend: cannelloni\n  actuator_path: can\n"
                                              "  supervision: {start_timeout_s: 4, "
                                              "start_attempts: 2}\n")));
  pid_t frozen = -1;
  const LauncherRun r = RunLauncher(config, dir + "/out", FreezeFirstPlant(&frozen));
  ASSERT_GT(frozen, 0) << "the plant was never seen";
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string first = dir + "/out/logs/proposed_start1/candump_proposed.log";
  const std::string second = dir + "/out/candump_proposed.log";
  ASSERT_TRUE(fs::is_regular_file(first)) << r.output;
  ASSERT_TRUE(fs::is_regular_file(second)) << r.output;
  // The first start's servos talked on the bus (their status frames) before it was stopped;
  // the second's record has the whole run's commands too, so the two records differ.
  EXPECT_GT(fs::file_size(first), 0u);
  EXPECT_NE(ReadText(first), ReadText(second));
}

// With one attempt a stall stays an error: nothing is tried again.
TEST(LauncherStart, OneAttemptMeansTheStallIsTheError) {
  const std::string dir = TestDir("start_no_retry");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(1.0, "[proposed]",
                                 BenchSection(kPlantPath + "  supervision: {start_timeout_s: 3, "
                                                           "start_attempts: 1}\n")));
  pid_t frozen = -1;
  const LauncherRun r = RunLauncher(config, dir + "/out", FreezeFirstPlant(&frozen));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("stalled"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not ready within 3"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hgv::launcher
