// hil_launcher on the host, DDS only (the plant runs the actuator model, so no CAN interface is
// needed): lockstep reproduces the model-in-the-loop runner bit for bit and twice the same; bad
// configs and missing QoS profiles start nothing; a killed, a silent participant and Ctrl-C end
// the run with an error that names it and a record that is kept.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include <nlohmann/json.hpp>

#include "hgv/mil/closed_loop.h"
#include "hgv/config/scenario_config.h"
#include "support/launcher_harness.h"

namespace hgv::test {
namespace launcher_host_test {

namespace fs = std::filesystem;

const std::string kPlantPath = "  actuator_path: plant\n";

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(ReadText(dir + "/summary.json"));
}

TEST(LauncherHost, LockstepOverDdsEqualsModelInTheLoopAndRepeatsExactly) {
  const std::string dir = TestDir("lockstep_equals_mil");
  const std::string text = PaperVariant(1.0, "[proposed, baseline]", BenchSection(kPlantPath));
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, text);

  const LauncherRun a = RunLauncher(config, dir + "/a");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const LauncherRun b = RunLauncher(config, dir + "/b");
  ASSERT_EQ(b.exit_code, 0) << b.output;

  // The reference: the model-in-the-loop runner in this process, same file, same seed.
  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(text, config);
  const nlohmann::json s = Summary(dir + "/a");
  EXPECT_EQ(s["mode"], "lockstep");
  EXPECT_EQ(s["transport"], "dds");
  EXPECT_TRUE(s["complete"].get<bool>());
  for (bench::ControllerKind kind : scenario.controllers) {
    bench::RunOptions o = bench::DefaultRunOptions(scenario, kind);
    o.record_history = false;
    const bench::RunResult mil = bench::RunClosedLoop(scenario, o);
    const auto& c = s["controllers"][bench::ToString(kind)];
    EXPECT_EQ(c["control_steps"].get<std::uint64_t>(), 1000u);
    for (int i = 0; i < 3; ++i) {
      // Same doubles through DDS, same order of operations: identical, not merely close.
      EXPECT_DOUBLE_EQ(c["sigma_deg"][i].get<double>(), mil.sigma_deg[i])
          << bench::ToString(kind) << " channel " << i;
    }
    const std::string history = std::string("/history_") + bench::ToString(kind) + ".csv";
    EXPECT_EQ(CsvRows(dir + "/a" + history), 100);  // 1 s every 0.01 s
    EXPECT_EQ(ReadText(dir + "/a" + history), ReadText(dir + "/b" + history))
        << "two lockstep runs of the same config and seed differ";
  }
  EXPECT_TRUE(fs::exists(dir + "/a/config.yaml"));
}

// The pipelined schedule: the plant integrates step k with the answer of step k-1. In lockstep
// that is deterministic, so the bench must equal the MIL runner with the same one-step delay bit
// for bit, and differ from the MIL runner without it (the delay is really there).
TEST(LauncherHost, PipelinedLockstepEqualsModelInTheLoopWithTheOneStepDelay) {
  const std::string dir = TestDir("pipelined_equals_mil");
  const std::string text = PaperVariant(
      1.0, "[proposed]", BenchSection(kPlantPath + "  realtime: {schedule: pipelined}\n"));
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, text);
  const LauncherRun a = RunLauncher(config, dir + "/a");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(text, config);
  bench::RunOptions o = bench::DefaultRunOptions(scenario, bench::ControllerKind::kProposed);
  o.record_history = false;
  o.schedule = bench::Schedule::kPipelined;
  const bench::RunResult delayed = bench::RunClosedLoop(scenario, o);
  o.schedule = bench::Schedule::kChain;
  const bench::RunResult chain = bench::RunClosedLoop(scenario, o);
  const nlohmann::json s = Summary(dir + "/a");
  EXPECT_EQ(s["schedule"], "pipelined");
  const auto& c = s["controllers"]["proposed"];
  EXPECT_EQ(c["control_steps"].get<std::uint64_t>(), 1000u);
  bool differs_from_chain = false;
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(c["sigma_deg"][i].get<double>(), delayed.sigma_deg[i]) << "channel " << i;
    EXPECT_DOUBLE_EQ(s["model_in_the_loop"]["proposed"]["lockstep_minus_mil_pct"][i].get<double>(),
                     0.0);
    differs_from_chain = differs_from_chain || delayed.sigma_deg[i] != chain.sigma_deg[i];
  }
  EXPECT_TRUE(differs_from_chain) << "the one-step delay changed nothing";
}

TEST(LauncherHost, BadConfigNamesTheKeyAndStartsNothing) {
  const std::string dir = TestDir("bad_config");
  struct Case {
    std::string bench_extra, expected;
  } cases[] = {
      {"  uml:\n    bitrate: 500000\n", "bench.uml.bitrate: unknown key"},
      {"  supervision:\n    silence_timeout_s: -1\n", "bench.supervision.silence_timeout_s"},
      {"  participants:\n    plant: maybe\n", "bench.participants.plant: must be one of"},
      {"  mode: turbo\n", "bench.mode"},
  };
  int n = 0;
  for (const Case& c : cases) {
    const std::string config = dir + "/bad" + std::to_string(n) + ".yaml";
    const std::string out = dir + "/out" + std::to_string(n++);
    WriteText(config, PaperVariant(1.0, "[proposed]", BenchSection(c.bench_extra)));
    const LauncherRun r = RunLauncher(config, out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("nothing was started"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a rejected config created its output folder";
  }
}

// The repository's QoS file with the first `from` after `profile_open` replaced by `to` (up to and
// including `from` when `to_end` is set, i.e. `from` ends the erased block), written to dir, and
// a 1 s plant-path scenario using it. Returns the scenario's path ("" if `from` is not there).
std::string ScenarioWithEditedQos(const std::string& dir, const std::string& profile_open,
                                  const std::string& from, const std::string& to, bool to_end,
                                  const std::string& more_bench = "") {
  std::string xml = ReadText(std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml");
  const auto begin = xml.find(profile_open);
  const auto at = begin == std::string::npos ? begin : xml.find(from, begin);
  if (at == std::string::npos) return "";
  if (to_end) {
    xml.replace(begin, at + from.size() - begin, to);
  } else {
    xml.replace(at, from.size(), to);
  }
  WriteText(dir + "/qos.xml", xml);
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(1.0, "[proposed]",
                                 "bench:\n" + kPlantPath + "  dds:\n    qos_profiles: " + dir +
                                     "/qos.xml\n" + more_bench));
  return config;
}

TEST(LauncherHost, MissingQosProfileStartsNothing) {
  const std::string dir = TestDir("missing_qos");
  const std::string config = ScenarioWithEditedQos(
      dir, "<data_reader profile_name=\"actuator_feedback\">", "</data_reader>", "", true);
  ASSERT_FALSE(config.empty());
  const LauncherRun r = RunLauncher(config, dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("data_reader QoS profile 'actuator_feedback' not found"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(LauncherHost, QosThatCannotMatchStopsTheStartNamingTopicAndPolicy) {
  const std::string dir = TestDir("incompatible_qos");
  // The plant's measurement writer offers best effort; the controller's reader requires reliable.
  // A start timeout far beyond the test's: only failing at once passes.
  const std::string config = ScenarioWithEditedQos(
      dir, "<data_writer profile_name=\"measurement\">", "<reliability><kind>RELIABLE</kind>",
      "<reliability><kind>BEST_EFFORT</kind>", false,
      "  supervision:\n    start_timeout_s: 3000\n");
  ASSERT_FALSE(config.empty());
  const LauncherRun r = RunLauncher(config, dir + "/out");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("QoS cannot match"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("topic measurement"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("RELIABILITY"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("not ready within"), std::string::npos) << r.output;
  // Nothing ran, so there is no sigma: not a table of zeros.
  EXPECT_NE(r.output.find("no step was recorded: no sigma table"), std::string::npos) << r.output;
  const nlohmann::json s = Summary(dir + "/out");
  EXPECT_FALSE(s["complete"].get<bool>());
  EXPECT_TRUE(s["controllers"]["proposed"]["sigma_deg"].is_null()) << s["controllers"].dump();
}

// A participant switched to `external` is started by hand with the command line the launcher
// prints; the run is then the same as with the launcher's own child, bit for bit.
TEST(LauncherHost, ExternalParticipantStartedByHandRunsTheSameLoop) {
  const std::string dir = TestDir("external_controller");
  const std::string config = dir + "/scenario.yaml";
  const std::string text = PaperVariant(
      1.0, "[proposed]", BenchSection(kPlantPath + "  participants:\n    controller: external\n"));
  WriteText(config, text);
  const std::string out = dir + "/out";
  const std::string marker = "Start it with: ";
  pid_t by_hand = -1;
  std::string start_line;
  const LauncherRun r = RunLauncher(config, out, [&](pid_t) {
    const std::string log = ReadText(out + ".log");
    const auto at = log.find(marker);
    if (at == std::string::npos) return false;
    const auto end = log.find('\n', at);
    if (end == std::string::npos) return false;
    const std::string command = log.substr(at + marker.size(), end - at - marker.size());
    start_line = command;
    by_hand = fork();
    if (by_hand == 0) {
      const std::string sh = command + " > '" + dir + "/controller_by_hand.log' 2>&1";
      execl("/bin/sh", "sh", "-c", sh.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return true;
  });
  ASSERT_GT(by_hand, 0) << "the launcher never printed how to start the external controller\n"
                        << r.output;
  int status = 0;
  for (int i = 0; i < 500 && waitpid(by_hand, &status, WNOHANG) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (waitpid(by_hand, &status, WNOHANG) == 0) {
    kill(by_hand, SIGKILL);
    waitpid(by_hand, &status, 0);
    ADD_FAILURE() << "the hand-started controller did not leave on the launcher's stop";
  }
  ASSERT_EQ(r.exit_code, 0) << r.output << ReadText(dir + "/controller_by_hand.log");
  EXPECT_NE(r.output.find("participant 'controller' is external"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/logs/controller_proposed.log")) << "the launcher started it";
  // The line names the run plan and nothing the plan holds (one home per value).
  EXPECT_NE(start_line.find("'--plan' '" + out + "/plan.yaml'"), std::string::npos) << start_line;
  EXPECT_EQ(start_line.find("--domain"), std::string::npos) << start_line;

  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(text, config);
  bench::RunOptions o = bench::DefaultRunOptions(scenario, bench::ControllerKind::kProposed);
  o.record_history = false;
  const bench::RunResult mil = bench::RunClosedLoop(scenario, o);
  const nlohmann::json s = Summary(out);
  EXPECT_TRUE(s["complete"].get<bool>());
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(s["controllers"]["proposed"]["sigma_deg"][i].get<double>(), mil.sigma_deg[i]);
  }
}

// Waits until the launcher (running into `out`) has a child `comm` and has started the run, then
// `delay` more (steps are being recorded however loaded the machine), then sends it `signal`.
std::function<bool(pid_t)> SignalChildAfter(const std::string& out, const std::string& comm,
                                            int signal, std::chrono::milliseconds delay,
                                            pid_t* victim) {
  auto started_at = std::make_shared<std::chrono::steady_clock::time_point>();
  auto started = std::make_shared<bool>(false);
  return [=](pid_t launcher) {
    if (*victim <= 0) {
      *victim = FindChild(launcher, comm);
      return false;
    }
    if (!*started) {
      *started = RunStarted(out);
      *started_at = std::chrono::steady_clock::now();
      return false;
    }
    if (std::chrono::steady_clock::now() - *started_at < delay) return false;
    kill(*victim, signal);
    return true;
  };
}

void ExpectPartialRecord(const std::string& out, const std::string& error_part) {
  ASSERT_TRUE(fs::exists(out + "/summary.json"));
  const nlohmann::json s = Summary(out);
  EXPECT_FALSE(s["complete"].get<bool>());
  const auto& c = s["controllers"]["proposed"];
  const std::uint64_t steps = c["control_steps"].get<std::uint64_t>();
  EXPECT_GT(steps, 0u);
  EXPECT_LT(steps, 20000u);
  EXPECT_NE(c["bench"]["error"].get<std::string>().find(error_part), std::string::npos)
      << c["bench"]["error"];
  // Every recorded step is in the history (one row per 10 steps).
  EXPECT_EQ(CsvRows(out + "/history_proposed.csv"), static_cast<int>((steps + 9) / 10));
}

TEST(LauncherHost, KilledParticipantEndsTheRunNamingItAndKeepsTheRecord) {
  const std::string dir = TestDir("killed");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(20.0, "[proposed]", BenchSection(kPlantPath)));
  pid_t victim = -1;
  const LauncherRun r =
      RunLauncher(config, dir + "/out",
                  SignalChildAfter(dir + "/out", "hil_controller_node", SIGKILL,
                                   std::chrono::milliseconds(1500), &victim));
  ASSERT_GT(victim, 0) << "the controller was never seen\n" << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participant 'controller'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("killed by signal 9"), std::string::npos) << r.output;
  ExpectPartialRecord(dir + "/out", "controller");
}

// The silence timeout leaves room for a starved machine: with 1 s, the ASan suite run in parallel
// once named the controller (which beats every 0.1 s from its waiting loop) instead of the
// stopped plant; alone under ASan it passes. On a starved host 1 s of silence can be scheduling.
TEST(LauncherHost, SilentParticipantEndsTheRunNamingIt) {
  const std::string dir = TestDir("silent");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config,
            PaperVariant(
                20.0, "[proposed]",
                BenchSection(
                    kPlantPath +
                    "  supervision:\n    heartbeat_period_s: 0.1\n    silence_timeout_s: 3.0\n")));
  pid_t victim = -1;
  const LauncherRun r =
      RunLauncher(config, dir + "/out",
                  SignalChildAfter(dir + "/out", "hil_plant_node", SIGSTOP,
                                   std::chrono::milliseconds(1500), &victim));
  ASSERT_GT(victim, 0) << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("participant 'plant' fell silent"), std::string::npos) << r.output;
  ExpectPartialRecord(dir + "/out", "plant");
  EXPECT_NE(kill(victim, 0), 0) << "the stopped plant was left behind";
}

// alpha 89.5 deg pitching up at 900 deg/s passes 90 deg within the first 1 ms step. The plant
// stops there; the controller then waits for a measurement that never comes. The launcher must
// say so at once (not wait out the 600 s step timeout and call it a stall), keep the record, mark
// the summary incomplete and exit with the divergence's own code, as the MIL runner does.
TEST(LauncherHost, ADivergenceAtTheFirstStepIsReportedAtOnceWithItsOwnExitCode) {
  const std::string dir = TestDir("diverged");
  std::string text = PaperVariant(
      20.0, "[proposed]", BenchSection(kPlantPath + "  supervision: {step_timeout_s: 600}\n"));
  text = std::regex_replace(text, std::regex("\n  alpha_deg: 2.0"), "\n  alpha_deg: 89.5");
  text = std::regex_replace(text, std::regex("\n  q_degps: 0.0"), "\n  q_degps: 900.0");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, text);
  const LauncherRun r = RunLauncher(config, dir + "/out");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("DIVERGED: proposed left the envelope at t = 0.001 s (|alpha| > 90 deg)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("stalled"), std::string::npos) << r.output;
  const nlohmann::json s = Summary(dir + "/out");
  EXPECT_FALSE(s["complete"].get<bool>());
  const auto& c = s["controllers"]["proposed"];
  EXPECT_TRUE(c["diverged"].get<bool>());
  EXPECT_DOUBLE_EQ(c["diverged_at_s"].get<double>(), 0.001);
  EXPECT_EQ(c["diverged_reason"], "|alpha| > 90 deg");
  EXPECT_EQ(c["control_steps"].get<std::uint64_t>(), 1u);
  // The model-in-the-loop runner diverges at the same instant.
  EXPECT_DOUBLE_EQ(s["model_in_the_loop"]["proposed"]["diverged_at_s"].get<double>(), 0.001);
}

TEST(LauncherHost, CtrlCStopsEverythingAndKeepsTheRecord) {
  const std::string dir = TestDir("ctrl_c");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(20.0, "[proposed]", BenchSection(kPlantPath)));
  pid_t plant = -1, controller = -1;
  auto started = std::make_shared<std::chrono::steady_clock::time_point>();
  const LauncherRun r = RunLauncher(config, dir + "/out", [&](pid_t launcher) {
    if (plant <= 0 || controller <= 0 || !RunStarted(dir + "/out")) {
      plant = FindChild(launcher, "hil_plant_node");
      controller = FindChild(launcher, "hil_controller_node");
      *started = std::chrono::steady_clock::now();
      return false;
    }
    if (std::chrono::steady_clock::now() - *started < std::chrono::milliseconds(1500)) return false;
    kill(launcher, SIGINT);
    return true;
  });
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted"), std::string::npos) << r.output;
  EXPECT_NE(kill(plant, 0), 0);
  EXPECT_NE(kill(controller, 0), 0);
  ExpectPartialRecord(dir + "/out", "interrupted");
}

}  // namespace launcher_host_test
}  // namespace hgv::test
