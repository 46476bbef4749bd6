// The whole bench over DDS and a real vcan: plant, controller, bridge and servo emulator as
// processes, lockstep, on the host's vcan0 where it has one, else inside user-mode Linux (the
// launcher chooses and the summary says which). Short scenarios: DDS inside the guest is slow.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "hgv/mil/closed_loop.h"
#include "hgv/config/scenario_config.h"
#include "support/launcher_harness.h"

namespace hgv::test {
namespace {

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

int CountFrames(const std::string& candump_log, const std::string& id) {
  const std::string text = ReadText(candump_log);
  int n = 0;
  for (std::string::size_type p = 0; (p = text.find(" " + id + "#", p)) != std::string::npos; ++p) {
    ++n;
  }
  return n;
}

TEST(LauncherVcan, LockstepOverDdsAndVcanReproducesModelInTheLoop) {
  const std::string dir = TestDir("vcan_lockstep");
  const std::string text = PaperVariant(0.5, "[proposed]", BenchSection(""));
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, text);
  const LauncherRun r = RunLauncher(config, dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::cout << "500 lockstep steps over DDS and vcan: " << r.wall_s << " s wall\n";

  const nlohmann::json s = Summary(dir + "/out");
  EXPECT_EQ(s["can_interface"], "vcan0");
  EXPECT_EQ(s["actuator_path"], "can");
  const std::string env = s["environment"];
  EXPECT_TRUE(env == "host" || env == "user-mode-linux") << env;
  std::cout << "environment: " << env << "\n";
  EXPECT_TRUE(s["complete"].get<bool>());

  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(text, config);
  bench::RunOptions o = bench::DefaultRunOptions(scenario, bench::ControllerKind::kProposed);
  o.record_history = false;
  const bench::RunResult mil = bench::RunClosedLoop(scenario, o);
  const auto& c = s["controllers"]["proposed"];
  EXPECT_EQ(c["control_steps"].get<std::uint64_t>(), 500u);
  for (int i = 0; i < 3; ++i) {
    const double lockstep = c["sigma_deg"][i].get<double>();
    // The only difference is the CAN quantization of the deflections (0.01 deg per bit).
    EXPECT_NEAR(lockstep, mil.sigma_deg[i], 0.01 * mil.sigma_deg[i]) << "channel " << i;
    EXPECT_NE(lockstep, mil.sigma_deg[i]) << "no quantization at all: the CAN path was not used";
  }
  // Every step's command and feedback went over the bus, for every surface.
  const std::string candump = dir + "/out/candump_proposed.log";
  for (const char* id : {"110", "111", "112", "210", "211", "212"}) {
    EXPECT_GE(CountFrames(candump, id), 500) << id;
  }
  EXPECT_GT(CountFrames(candump, "710"), 0) << "no servo heartbeat on the bus";
}

TEST(LauncherVcan, TwoLockstepRunsAreIdentical) {
  const std::string dir = TestDir("vcan_repeat");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(0.2, "[proposed]", BenchSection("")));
  ASSERT_NE(ExpectTwoLockstepRunsIdentical(config, dir), "");
  EXPECT_EQ(Summary(dir + "/a")["controllers"]["proposed"]["sigma_deg"],
            Summary(dir + "/b")["controllers"]["proposed"]["sigma_deg"]);
}

}  // namespace
}  // namespace hgv::test
