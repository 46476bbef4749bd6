// Issue 14: an external servo that persists across runs. One servo emulator, started once by
// the test as a third party would start a real actuator (participants.servo_emulator:
// external, over cannelloni on the host), serves both controllers' runs of one `./bench/hil run`.
// Before, the second run began where the first had left the surfaces (+109 % / +976 % against
// the model-in-the-loop sigmas); with the run start from a verified state, both runs are within
// 1 % of the model-in-the-loop runner's, and the record holds where each run started.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cmath>
#include <regex>

#include <nlohmann/json.hpp>

#include "hgv/config/scenario_config.h"
#include "hgv/mil/closed_loop.h"
#include "support/launcher_harness.h"

namespace hgv::test {
namespace launcher_persistent_servo_test {

constexpr double kDurationS = 5.0;

std::string ExternalServoBench() {
  return std::string("bench:\n  dds:\n    qos_profiles: ") + HGV_SOURCE_DIR +
         "/config/qos/hgv_qos.xml\n  can:\n    backend: cannelloni\n    mapping: " +
         HGV_SOURCE_DIR +
         "/config/can/emulated_servos.yaml\n  faults:\n    injection: bridge\n"
         "  participants:\n    servo_emulator: external\n";
}

// Starts the servo the launcher asks for, once: it then serves every run of the session.
pid_t StartServoOnce(const std::string& out, const std::string& log_file) {
  const std::string log = ReadText(out + ".log");
  const std::string marker =
      "participant 'servo_emulator' is external; waiting for it. Start it with: ";
  const auto at = log.find(marker);
  if (at == std::string::npos) return -1;
  const auto end = log.find(" (or servos of your own", at);
  if (end == std::string::npos) return -1;
  const std::string command = log.substr(at + marker.size(), end - at - marker.size());
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string sh = "exec " + command + " > '" + log_file + "' 2>&1";
    execl("/bin/sh", "sh", "-c", sh.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(LauncherPersistentServo, BothRunsOnOneExternalServoMatchModelInTheLoop) {
  const std::string dir = TestDir("persistent_servo");
  const std::string config = dir + "/scenario.yaml";
  const std::string text = PaperVariant(kDurationS, "[proposed, baseline]", ExternalServoBench());
  WriteText(config, text);
  const std::string out = dir + "/out";
  pid_t servo = -1;
  const LauncherRun r = RunLauncher(config, out, [&](pid_t) {
    servo = StartServoOnce(out, dir + "/servo.log");
    return servo > 0;
  });
  ASSERT_GT(servo, 0) << r.output;
  kill(servo, SIGTERM);
  int status = 0;
  waitpid(servo, &status, 0);
  ASSERT_EQ(r.exit_code, 0) << r.output << ReadText(dir + "/servo.log");

  const nlohmann::json s = nlohmann::json::parse(ReadText(out + "/summary.json"));
  EXPECT_TRUE(s["complete"].get<bool>());
  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(text, config);
  const char* surfaces[3] = {"aileron", "elevator", "rudder"};
  for (bench::ControllerKind kind : scenario.controllers) {
    const char* name = bench::ToString(kind);
    bench::RunOptions o = bench::DefaultRunOptions(scenario, kind);
    o.record_history = false;
    const bench::RunResult mil = bench::RunClosedLoop(scenario, o);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(s["controllers"][name]["sigma_deg"][i].get<double>() / mil.sigma_deg[i], 1.0,
                  0.01)
          << name << " channel " << i;
    }
    const nlohmann::json& start = s["controllers"][name]["bench"]["can"]["bridge"]["run_start"];
    ASSERT_EQ(start["status"], "ready") << start.dump(1);
    // The servo is the configured one: no step differs from the model by more than the tolerance.
    const nlohmann::json& model = s["controllers"][name]["bench"]["can"]["bridge"]["model_check"];
    EXPECT_TRUE(model["first_divergence"].is_null()) << model.dump(1);
    for (const char* surface : surfaces) {
      EXPECT_EQ(model["divergent_steps"][surface], 0) << name;
      EXPECT_LT(model["max_error_deg"][surface].get<double>(), 0.02) << name;
    }
    for (const char* surface : surfaces) {
      EXPECT_NEAR(start["position_at_step0_deg"][surface].get<double>(), 0.0, 0.05) << name;
    }
  }
  // The second run's servo had to be brought back: run 1 left it off neutral.
  const auto commands = [&](const char* c) {
    return s["controllers"][c]["bench"]["can"]["bridge"]["run_start"]["commands"].get<int>();
  };
  EXPECT_GT(commands("baseline"), commands("proposed") + 10);
  // The servo saw two run starts and never a stale or out-of-window step.
  const nlohmann::json stats =
      nlohmann::json::parse(ReadText(out + "/logs/can_servo_emulator_proposed.json"));
  for (const char* surface : surfaces) {
    EXPECT_EQ(stats[surface]["run_starts"], 2) << stats.dump(1);
    EXPECT_EQ(stats[surface]["stale_commands"], 0);
    EXPECT_EQ(stats[surface]["commands_rejected"]["step"], 0);
  }
}

// Issue 14 item 4: a servo that is not the configured one (30 rad/s where the scenario says 40),
// with model_check.fatal, ends the run at its first divergent step, named.
TEST(LauncherPersistentServo, AServoThatIsNotTheConfiguredModelStopsTheRunWhenFatal) {
  const std::string dir = TestDir("persistent_servo_mismatch");
  const std::string mapping = dir + "/mapping.yaml";
  const std::string shipped =
      ReadText(std::string(HGV_SOURCE_DIR) + "/config/can/emulated_servos.yaml");
  WriteText(mapping,
            std::regex_replace(shipped, std::regex("\n  fatal: false"), "\n  fatal: true"));
  std::string bench = ExternalServoBench();
  bench = std::regex_replace(bench, std::regex("mapping: [^\n]*"), "mapping: " + mapping);
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(2.0, "[proposed]", bench));
  const std::string out = dir + "/out";
  pid_t servo = -1;
  const LauncherRun r = RunLauncher(config, out, [&](pid_t) {
    const std::string external = out + "/can_mapping.yaml";
    if (ReadText(out + ".log").find("is external") == std::string::npos) return false;
    std::string text = ReadText(external);
    if (text.find("bandwidth_radps") == std::string::npos) return false;
    text = std::regex_replace(text, std::regex("bandwidth_radps: [^\n]*"), "bandwidth_radps: 30");
    WriteText(dir + "/slow_servo.yaml", text);
    servo = fork();
    if (servo == 0) {
      const std::string sh = "exec " + std::string(HGV_SERVO_EMULATOR_EXE) + " -c '" + dir +
                             "/slow_servo.yaml' --peer > '" + dir + "/servo.log' 2>&1";
      execl("/bin/sh", "sh", "-c", sh.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return true;
  });
  ASSERT_GT(servo, 0) << r.output;
  kill(servo, SIGTERM);
  int status = 0;
  waitpid(servo, &status, 0);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("servo model mismatch (model_check.fatal): "), std::string::npos)
      << r.output;
  const nlohmann::json s = nlohmann::json::parse(ReadText(out + "/summary.json"));
  EXPECT_FALSE(s["complete"].get<bool>());
  const nlohmann::json& model =
      s["controllers"]["proposed"]["bench"]["can"]["bridge"]["model_check"];
  EXPECT_FALSE(model["first_divergence"].is_null()) << model.dump(1);
}

}  // namespace launcher_persistent_servo_test
}  // namespace hgv::test
