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
namespace launcher_start_retry_test {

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

struct FrozenStart {
  std::string dir, config;  // the test's folder; the scenario written into it
  pid_t frozen = -1;        // the first plant, frozen
  LauncherRun run;
};

// The proposed controller for `duration_s` in TestDir(`name`), its first plant frozen; `bench`
// is what follows the bench section's can mapping (the actuator path), then the supervision.
FrozenStart RunWithFirstPlantFrozen(const std::string& name, double duration_s,
                                    const std::string& bench, int start_timeout_s, int attempts) {
  FrozenStart f;
  f.dir = TestDir(name);
  f.config = f.dir + "/scenario.yaml";
  WriteText(f.config,
            PaperVariant(duration_s, "[proposed]",
                         BenchSection(bench + "  supervision: {start_timeout_s: " +
                                      std::to_string(start_timeout_s) +
                                      ", start_attempts: " + std::to_string(attempts) + "}\n")));
  f.run = RunLauncher(f.config, f.dir + "/out", FreezeFirstPlant(&f.frozen));
  return f;
}

TEST(LauncherStart, AStalledStartIsTriedAgainWithFreshProcessesAndRecorded) {
  const FrozenStart f = RunWithFirstPlantFrozen("start_retry", 1.0, kPlantPath, 4, 2);
  ASSERT_GT(f.frozen, 0) << "the plant was never seen";
  EXPECT_NE(kill(f.frozen, 0), 0) << "the frozen plant outlived the run";
  ASSERT_EQ(f.run.exit_code, 0) << f.run.output;
  EXPECT_NE(f.run.output.find("start 1 of 2 stalled (not ready within 4"), std::string::npos)
      << f.run.output;
  const nlohmann::json s =
      nlohmann::json::parse(ReadText(f.dir + "/out/summary.json"))["controllers"]["proposed"];
  EXPECT_EQ(s["bench"]["start_attempts"], 2) << s.dump(1);
  ASSERT_EQ(s["bench"]["stalled_starts"].size(), 1u);
  EXPECT_NE(s["bench"]["stalled_starts"][0].get<std::string>().find("'plant'"), std::string::npos);
  EXPECT_TRUE(fs::exists(f.dir + "/out/logs/proposed_start1/plant_proposed.log"));
  EXPECT_TRUE(fs::exists(f.dir + "/out/logs/plant_proposed.log"));
  // The second start's run is the whole run: as model-in-the-loop, to the bit.
  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(ReadText(f.config), f.config);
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
  const FrozenStart f = RunWithFirstPlantFrozen(
      "start_retry_can", 0.2, "    backend: cannelloni\n  actuator_path: can\n", 4, 2);
  ASSERT_GT(f.frozen, 0) << "the plant was never seen";
  ASSERT_EQ(f.run.exit_code, 0) << f.run.output;
  const std::string first = f.dir + "/out/logs/proposed_start1/candump_proposed.log";
  const std::string second = f.dir + "/out/candump_proposed.log";
  ASSERT_TRUE(fs::is_regular_file(first)) << f.run.output;
  ASSERT_TRUE(fs::is_regular_file(second)) << f.run.output;
  // The first start's servos talked on the bus (their status frames) before it was stopped;
  // the second's record has the whole run's commands too, so the two records differ.
  EXPECT_GT(fs::file_size(first), 0u);
  EXPECT_NE(ReadText(first), ReadText(second));
}

// With one attempt a stall stays an error: nothing is tried again.
TEST(LauncherStart, OneAttemptMeansTheStallIsTheError) {
  const LauncherRun r = RunWithFirstPlantFrozen("start_no_retry", 1.0, kPlantPath, 3, 1).run;
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("stalled"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not ready within 3"), std::string::npos) << r.output;
}

}  // namespace launcher_start_retry_test
}  // namespace hgv::launcher
