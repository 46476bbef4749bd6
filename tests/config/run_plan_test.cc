// The resolved run plan (hgv/config/run_plan.h): what the launcher resolves is what every
// participant reads back from plan.yaml, field by field; a plan missing a key or carrying an
// unknown one is refused naming plan.yaml and the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>

#include "hgv/config/can_placement.h"
#include "hgv/config/run_plan.h"
#include "hgv/mil/closed_loop.h"
#include "support/files.h"

namespace hgv::config {
namespace run_plan_test {

namespace fs = std::filesystem;

std::string Config(const std::string& name) {
  return std::string(HGV_SOURCE_DIR) + "/config/" + name;
}

std::string WorkDir(const std::string& name) {
  const std::string dir = std::string(HGV_TEST_WORK_DIR) + "/" + name;
  fs::create_directories(dir);
  return dir;
}

constexpr int kLauncherPid = 4242;  // domain 1 + 4242 % 200 = 43

void ExpectRamp(const actuator::PiecewiseRamp& a, const actuator::PiecewiseRamp& b) {
  EXPECT_EQ(a.before, b.before);
  EXPECT_EQ(a.start_value, b.start_value);
  EXPECT_EQ(a.end_value, b.end_value);
  EXPECT_EQ(a.t_start_s, b.t_start_s);
  EXPECT_EQ(a.t_end_s, b.t_end_s);
}

void ExpectFault(const actuator::SurfaceFault& a, const actuator::SurfaceFault& b) {
  EXPECT_EQ(a.mode, b.mode);
  ExpectRamp(a.gain, b.gain);
  ExpectRamp(a.bias_rad, b.bias_rad);
  EXPECT_EQ(a.t_start_s, b.t_start_s);
  EXPECT_EQ(a.stuck_at_given_position, b.stuck_at_given_position);
  EXPECT_EQ(a.stuck_position_rad, b.stuck_position_rad);
  EXPECT_EQ(a.floating_time_constant_s, b.floating_time_constant_s);
}

// The values read field by field; the rest (vehicle, uncertainty, reference, noise, gains) by the
// closed loop they drive: 0.2 s of it must be the same bit for bit.
void ExpectScenario(const bench::ScenarioConfig& a, const bench::ScenarioConfig& b) {
  EXPECT_EQ(a.source_path, b.source_path);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.initial_state.x, b.initial_state.x);
  EXPECT_EQ(a.steps.plant_step_s, b.steps.plant_step_s);
  EXPECT_EQ(a.steps.control_period_s, b.steps.control_period_s);
  EXPECT_EQ(a.servo.bandwidth_radps, b.servo.bandwidth_radps);
  EXPECT_EQ(a.servo.position_limit_rad, b.servo.position_limit_rad);
  EXPECT_EQ(a.servo.rate_limit_radps, b.servo.rate_limit_radps);
  for (int i = 0; i < 3; ++i) ExpectFault(a.faults[i], b.faults[i]);
  EXPECT_EQ(a.controllers, b.controllers);
  bench::ScenarioConfig short_a = a, short_b = b;
  short_a.duration_s = short_b.duration_s = 0.2;
  const auto run = [](const bench::ScenarioConfig& c) {
    return bench::RunClosedLoop(c, bench::DefaultRunOptions(c, bench::ControllerKind::kProposed));
  };
  const bench::RunResult ra = run(short_a), rb = run(short_b);
  ASSERT_EQ(ra.history.size(), rb.history.size());
  ASSERT_FALSE(ra.history.empty());
  for (std::size_t k = 0; k < ra.history.size(); ++k) {
    ASSERT_EQ(ra.history[k].x1_true, rb.history[k].x1_true) << "sample " << k;
    ASSERT_EQ(ra.history[k].command_rad, rb.history[k].command_rad) << "sample " << k;
  }
  EXPECT_EQ(ra.sigma_deg, rb.sigma_deg);
}

void ExpectRealtimeParticipant(const bench::RealtimeParticipantConfig& a,
                               const bench::RealtimeParticipantConfig& b) {
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.fifo_priority, b.fifo_priority);
  EXPECT_EQ(a.cpus, b.cpus);
  EXPECT_EQ(a.slow_every, b.slow_every);
  EXPECT_EQ(a.slow_us, b.slow_us);
}

void ExpectBench(const bench::BenchConfig& a, const bench::BenchConfig& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.actuator_path, b.actuator_path);
  EXPECT_EQ(a.dds.domain_id, b.dds.domain_id);
  EXPECT_EQ(a.dds.qos_profiles, b.dds.qos_profiles);
  EXPECT_EQ(a.dds.participant_profile, b.dds.participant_profile);
  EXPECT_EQ(a.can.backend, b.can.backend);
  EXPECT_EQ(a.can.interface, b.can.interface);
  EXPECT_EQ(a.can.environment, b.can.environment);
  EXPECT_EQ(a.can.mapping, b.can.mapping);
  EXPECT_EQ(a.can.candump, b.can.candump);
  EXPECT_EQ(a.faults.injection, b.faults.injection);
  EXPECT_EQ(a.participants.plant, b.participants.plant);
  EXPECT_EQ(a.participants.controller, b.participants.controller);
  EXPECT_EQ(a.participants.bridge, b.participants.bridge);
  EXPECT_EQ(a.participants.servo_emulator, b.participants.servo_emulator);
  EXPECT_EQ(a.supervision.heartbeat_period_s, b.supervision.heartbeat_period_s);
  EXPECT_EQ(a.supervision.silence_timeout_s, b.supervision.silence_timeout_s);
  EXPECT_EQ(a.supervision.start_timeout_s, b.supervision.start_timeout_s);
  EXPECT_EQ(a.supervision.start_attempts, b.supervision.start_attempts);
  EXPECT_EQ(a.supervision.step_timeout_s, b.supervision.step_timeout_s);
  EXPECT_EQ(a.supervision.resend_period_s, b.supervision.resend_period_s);
  EXPECT_EQ(a.record.history_period_s, b.record.history_period_s);
  EXPECT_EQ(a.record.batch_steps, b.record.batch_steps);
  EXPECT_EQ(a.realtime.grace_s, b.realtime.grace_s);
  EXPECT_EQ(a.realtime.lock_memory, b.realtime.lock_memory);
  EXPECT_EQ(a.realtime.timer_slack_ns, b.realtime.timer_slack_ns);
  EXPECT_EQ(a.realtime.feedback_timeout_s, b.realtime.feedback_timeout_s);
  EXPECT_EQ(a.realtime.schedule, b.realtime.schedule);
  ExpectRealtimeParticipant(a.realtime.plant, b.realtime.plant);
  ExpectRealtimeParticipant(a.realtime.controller, b.realtime.controller);
  ExpectRealtimeParticipant(a.realtime.bridge, b.realtime.bridge);
  ExpectRealtimeParticipant(a.realtime.servo_emulator, b.realtime.servo_emulator);
  EXPECT_EQ(a.uml.kernel, b.uml.kernel);
  EXPECT_EQ(a.uml.memory_mb, b.uml.memory_mb);
}

void ExpectMapping(const can::CanMappingConfig& a, const can::CanMappingConfig& b) {
  EXPECT_EQ(a.bus.backend, b.bus.backend);
  EXPECT_EQ(a.bus.interface, b.bus.interface);
  EXPECT_EQ(a.bus.bitrate_emulation_bps, b.bus.bitrate_emulation_bps);
  EXPECT_EQ(a.e2e.profile, b.e2e.profile);
  EXPECT_EQ(a.timing.command_period_s, b.timing.command_period_s);
  EXPECT_EQ(a.timing.heartbeat_period_s, b.timing.heartbeat_period_s);
  EXPECT_EQ(a.timing.heartbeat_timeout_s, b.timing.heartbeat_timeout_s);
  EXPECT_EQ(a.timing.feedback_timeout_s, b.timing.feedback_timeout_s);
  EXPECT_EQ(a.timing.command_timeout_s, b.timing.command_timeout_s);
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    const can::ServoChannelConfig &sa = a.servos[i], &sb = b.servos[i];
    EXPECT_EQ(sa.command.can_id, sb.command.can_id);
    EXPECT_EQ(sa.feedback.can_id, sb.feedback.can_id);
    EXPECT_EQ(sa.scaling.deflection_deg_per_bit, sb.scaling.deflection_deg_per_bit);
    EXPECT_EQ(sa.command_min_deg, sb.command_min_deg);
    EXPECT_EQ(sa.command_max_deg, sb.command_max_deg);
    EXPECT_EQ(sa.feedback_min_deg, sb.feedback_min_deg);
    EXPECT_EQ(sa.feedback_max_deg, sb.feedback_max_deg);
    EXPECT_EQ(sa.neutral_deg, sb.neutral_deg);
  }
}

void ExpectEmulator(const can::EmulatorConfig& a, const can::EmulatorConfig& b) {
  EXPECT_EQ(a.clock, b.clock);
  EXPECT_EQ(a.servo_period_s, b.servo_period_s);
  EXPECT_EQ(a.feedback_period_s, b.feedback_period_s);
  EXPECT_EQ(a.params.bandwidth_radps, b.params.bandwidth_radps);
  EXPECT_EQ(a.params.position_limit_rad, b.params.position_limit_rad);
  EXPECT_EQ(a.params.rate_limit_radps, b.params.rate_limit_radps);
  EXPECT_EQ(a.command_timeout_s, b.command_timeout_s);
  EXPECT_EQ(a.command_timeout_mode, b.command_timeout_mode);
  ASSERT_EQ(a.profiles.size(), b.profiles.size());
  for (std::size_t p = 0; p < a.profiles.size(); ++p) {
    EXPECT_EQ(a.profiles[p].name, b.profiles[p].name);
    for (int i = 0; i < 3; ++i) ExpectFault(a.profiles[p].faults[i], b.profiles[p].faults[i]);
  }
  EXPECT_EQ(a.initial_profile, b.initial_profile);
}

// The plan read back equals the resolved one, and its scenario what the config itself gives.
void ExpectRoundTrip(const std::string& config_name) {
  const std::string config = Config(config_name);
  const ResolvedRunPlan resolved = ResolveRunPlan(config, kLauncherPid);
  const std::string path = RunPlanPath(WorkDir("round_trip_" + config_name));
  WriteRunPlan(resolved, path);
  const RunPlan plan = LoadRunPlan(path);
  EXPECT_EQ(plan.path, path);
  ExpectScenario(plan.scenario, resolved.plan.scenario);
  ExpectScenario(plan.scenario, bench::LoadScenarioConfig(config));
  ExpectBench(plan.bench, resolved.plan.bench);
  ASSERT_EQ(plan.bench.actuator_path, bench::ActuatorPath::kCan);
  ExpectMapping(plan.mapping, resolved.plan.mapping);
  ExpectEmulator(plan.emulator, resolved.plan.emulator);
  // What the launcher decided: the domain from its pid, the link the bridge uses.
  EXPECT_EQ(plan.bench.dds.domain_id, 43);
  EXPECT_EQ(plan.mapping.bus.interface, plan.bench.can.interface);
  EXPECT_TRUE(fs::path(plan.bench.dds.qos_profiles).is_absolute());
  EXPECT_TRUE(fs::path(plan.bench.can.mapping).is_absolute());
  // The scenario's faults as the emulator's initial profile, its step as the servo period.
  const can::NamedFaultProfile& initial = plan.emulator.profiles[plan.emulator.initial_profile];
  EXPECT_EQ(initial.name, "scenario");
  EXPECT_EQ(plan.emulator.servo_period_s, plan.scenario.steps.plant_step_s);
  EXPECT_EQ(plan.mapping.timing.command_period_s, plan.scenario.steps.control_period_s);
}

TEST(RunPlan, PaperRoundTripsFieldByField) {
  ExpectRoundTrip("paper.yaml");
}

TEST(RunPlan, PaperRealtimeRoundTripsFieldByField) {
  ExpectRoundTrip("paper-realtime.yaml");
  EXPECT_TRUE(
      LoadRunPlan(RunPlanPath(WorkDir("round_trip_paper-realtime.yaml"))).bench.realtime_mode());
}

// Every leaf key path of a mapping ("supervision.step_timeout_s").
void LeafKeys(const YAML::Node& node, const std::string& prefix, std::set<std::string>& keys) {
  for (const auto& entry : node) {
    const std::string key = prefix + entry.first.Scalar();
    if (entry.second.IsMap()) {
      LeafKeys(entry.second, key + ".", keys);
    } else {
      keys.insert(key);
    }
  }
}

// The resolved bench section states every key of the loader (bench_config.cc, written out here
// by hand from it).
TEST(RunPlan, BenchSectionHasEveryKey) {
  const ResolvedRunPlan resolved = ResolveRunPlan(Config("paper.yaml"), kLauncherPid);
  std::set<std::string> keys;
  LeafKeys(resolved.document["scenario"]["bench"], "", keys);
  std::set<std::string> expected = {"mode",
                                    "actuator_path",
                                    "dds.domain_id",
                                    "dds.qos_profiles",
                                    "dds.participant_profile",
                                    "dds.security",
                                    "dds.security_keys",
                                    "dds.discovery_server_port",
                                    "can.backend",
                                    "can.interface",
                                    "can.environment",
                                    "can.mapping",
                                    "can.candump",
                                    "can.actuator_command",
                                    "faults.injection",
                                    "participants.plant",
                                    "participants.controller",
                                    "participants.bridge",
                                    "participants.servo_emulator",
                                    "supervision.heartbeat_period_s",
                                    "supervision.silence_timeout_s",
                                    "supervision.start_timeout_s",
                                    "supervision.start_attempts",
                                    "supervision.step_timeout_s",
                                    "supervision.resend_period_s",
                                    "record.history_period_s",
                                    "record.batch_steps",
                                    "realtime.grace_s",
                                    "realtime.lock_memory",
                                    "realtime.timer_slack_ns",
                                    "realtime.feedback_timeout_s",
                                    "realtime.schedule",
                                    "uml.kernel",
                                    "uml.memory_mb"};
  for (const char* p : {"plant", "controller", "bridge", "servo_emulator"}) {
    for (const char* k : {"fifo_priority", "cpus"}) {
      expected.insert(std::string("realtime.") + p + "." + k);
    }
  }
  expected.insert("realtime.plant.rate_hz");
  for (const char* p : {"controller", "bridge"}) {
    expected.insert(std::string("realtime.") + p + ".slow_every");
    expected.insert(std::string("realtime.") + p + ".slow_us");
  }
  EXPECT_EQ(keys, expected);
}

// A plan file edited: plan.yaml's text with `from` replaced by `to`.
std::string ErrorOfEdited(const std::string& name, const std::regex& from, const std::string& to) {
  const std::string dir = WorkDir(name);
  const ResolvedRunPlan resolved = ResolveRunPlan(Config("paper.yaml"), kLauncherPid);
  WriteRunPlan(resolved, dir + "/plan.yaml");
  const std::string text = test::ReadText(dir + "/plan.yaml");
  const std::string edited = std::regex_replace(text, from, to);
  EXPECT_NE(edited, text) << "the edit did not apply";
  test::WriteText(dir + "/plan.yaml", edited);
  try {
    LoadRunPlan(dir + "/plan.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RunPlan, MissingKeyIsRefused) {
  const std::string e = ErrorOfEdited("missing", std::regex("\n *step_timeout_s: [^\n]*"), "");
  EXPECT_NE(e.find("plan.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("scenario.bench.supervision.step_timeout_s: missing"), std::string::npos) << e;
}

TEST(RunPlan, UnknownKeyIsRefused) {
  const std::string e = ErrorOfEdited("unknown", std::regex("\n( *)step_timeout_s:"),
                                      "\n$1step_timeout: 3\n$1step_timeout_s:");
  EXPECT_NE(e.find("plan.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("scenario.bench.supervision.step_timeout: unknown key"), std::string::npos) << e;
}

TEST(RunPlan, UndecidedDomainIsRefused) {
  const std::string e =
      ErrorOfEdited("auto_domain", std::regex("domain_id: 43"), "domain_id: auto");
  EXPECT_NE(e.find("scenario.bench.dds.domain_id: must be decided"), std::string::npos) << e;
}

TEST(RunPlan, CannelloniAutoIsDecidedFromThePid) {
  const std::string dir = WorkDir("cannelloni");
  // (Default paths resolve from the extending file's folder: give the repository's.)
  test::WriteText(dir + "/cannelloni.yaml",
                  "extends: " + Config("paper.yaml") +
                      "\nbench:\n  dds: {qos_profiles: " + Config("qos/hgv_qos.xml") +
                      "}\n  can: {backend: cannelloni, interface: auto, mapping: " +
                      Config("can/emulated_servos.yaml") + "}\n");
  const ResolvedRunPlan r = ResolveRunPlan(dir + "/cannelloni.yaml", kLauncherPid);
  // 40000 + 2 (4242 % 10000) = 48484: the bridge's end, the servos take the other.
  const std::string link = "local=127.0.0.1:48484,remote=127.0.0.1:48485";
  EXPECT_EQ(r.plan.bench.can.interface, link);
  EXPECT_EQ(r.plan.mapping.bus.interface, link);
  WriteRunPlan(r, dir + "/plan.yaml");
  EXPECT_EQ(LoadRunPlan(dir + "/plan.yaml").mapping.bus.interface, link);
}

// auto is decided into the plan by the launcher's probe, asked only where a guest could matter;
// split gives the bridge the UDP link to the guest's gateway and keeps the servos on the vcan.
TEST(RunPlan, CanEnvironmentAutoIsDecidedAndSplitGivesTheBridgeTheGatewayLink) {
  int asked = 0;
  const auto split = [&asked](const bench::BenchConfig& b) {
    ++asked;
    EXPECT_EQ(b.can.interface, "vcan0");
    return bench::CanEnvironment::kSplit;
  };
  const ResolvedRunPlan r = ResolveRunPlan(Config("paper.yaml"), kLauncherPid, split);
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(r.plan.bench.can.environment, bench::CanEnvironment::kSplit);
  EXPECT_EQ(r.plan.mapping.bus.backend, "cannelloni");
  EXPECT_EQ(r.plan.mapping.bus.interface, "local=10.231.0.1:20000,remote=10.231.0.2:20001");
  const std::string dir = WorkDir("split");
  WriteRunPlan(r, dir + "/plan.yaml");
  const RunPlan back = LoadRunPlan(dir + "/plan.yaml");
  EXPECT_EQ(back.bench.can.environment, bench::CanEnvironment::kSplit);
  EXPECT_EQ(back.mapping.bus.interface, r.plan.mapping.bus.interface);
  const can::BusConfig servos = CanSideBus(back);
  EXPECT_EQ(servos.backend, "socketcan");
  EXPECT_EQ(servos.interface, "vcan0");

  // Nothing asks where no guest could matter: no probe given means host.
  EXPECT_EQ(ResolveRunPlan(Config("paper.yaml"), kLauncherPid).plan.bench.can.environment,
            bench::CanEnvironment::kHost);
  EXPECT_EQ(
      ResolveRunPlan(Config("paper-realtime.yaml"), kLauncherPid, split).plan.bench.can.environment,
      bench::CanEnvironment::kHost);
  EXPECT_EQ(asked, 1) << "asked for a cannelloni config";
}

TEST(RunPlan, APlanWithAnUndecidedEnvironmentIsRefused) {
  const std::string dir = WorkDir("undecided");
  ResolvedRunPlan r = ResolveRunPlan(Config("paper.yaml"), kLauncherPid);
  r.document["scenario"]["bench"]["can"]["environment"] = "auto";
  WriteRunPlan(r, dir + "/plan.yaml");
  try {
    LoadRunPlan(dir + "/plan.yaml");
    FAIL() << "an undecided environment was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bench.can.environment: must be decided in a plan"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace run_plan_test
}  // namespace hgv::config
