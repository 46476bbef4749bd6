// The bench: section loader: defaults without the section, every key checked with its path, and
// what lockstep needs of the rest of the scenario.
#include <gtest/gtest.h>

#include <regex>

#include "hgv/config/bench_config.h"
#include "support/files.h"

namespace hgv::bench {
namespace bench_config_test {

std::string Paper() {
  return test::ReadText(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
}

// The file lives in config/, so the relative defaults resolve to the repository's files.
const std::string kSource = std::string(HGV_SOURCE_DIR) + "/config/test.yaml";

BenchConfig Parse(const std::string& bench_section, std::string scenario = Paper()) {
  return ParseBenchConfig(ParseScenarioConfig(scenario + "\n" + bench_section, kSource));
}

std::string ErrorOf(const std::string& bench_section, std::string scenario = Paper()) {
  try {
    Parse(bench_section, scenario);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(BenchConfig, DefaultsWithoutSection) {
  const BenchConfig b = Parse("");
  EXPECT_EQ(b.mode, "lockstep");
  EXPECT_EQ(b.actuator_path, ActuatorPath::kCan);
  EXPECT_EQ(b.dds.domain_id, -1);
  EXPECT_EQ(b.dds.qos_profiles, std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml");
  EXPECT_EQ(b.dds.participant_profile, "hgv_participant_shm");
  EXPECT_EQ(b.can.interface, "vcan0");
  EXPECT_EQ(b.can.mapping, std::string(HGV_SOURCE_DIR) + "/config/can/emulated_servos.yaml");
  EXPECT_EQ(b.participants.servo_emulator, Launch::kLaunch);
  EXPECT_EQ(b.record.batch_steps, 50);
  EXPECT_EQ(b.faults.injection, FaultInjection::kServoEmulator);
}

TEST(BenchConfig, ValuesAreRead) {
  const BenchConfig b = Parse(
      "bench:\n  actuator_path: plant\n  dds: {domain_id: 17}\n  can: {interface: can0, "
      "environment: host, candump: false}\n  participants: {servo_emulator: external}\n"
      "  supervision: {silence_timeout_s: 2.5}\n  record: {batch_steps: 10}\n");
  EXPECT_EQ(b.actuator_path, ActuatorPath::kPlant);
  EXPECT_EQ(b.dds.domain_id, 17);
  EXPECT_EQ(b.can.interface, "can0");
  EXPECT_EQ(b.can.environment, CanEnvironment::kHost);
  EXPECT_FALSE(b.can.candump);
  EXPECT_EQ(b.participants.servo_emulator, Launch::kExternal);
  EXPECT_EQ(b.participants.plant, Launch::kLaunch);
  EXPECT_DOUBLE_EQ(b.supervision.silence_timeout_s, 2.5);
  EXPECT_EQ(b.supervision.start_attempts, 2);  // the default
  EXPECT_EQ(Parse("bench:\n  supervision: {start_attempts: 3}\n").supervision.start_attempts, 3);
  EXPECT_EQ(b.record.batch_steps, 10);
}

TEST(BenchConfig, ErrorsNameTheKeyPathAndLine) {
  const std::string paper = Paper();
  const int first_bench_line =
      static_cast<int>(std::count(paper.begin(), paper.end(), '\n')) + 2;  // after "\n"
  std::string e = ErrorOf("bench:\n  dds:\n    domian_id: 3\n");
  EXPECT_NE(e.find("bench.dds.domian_id: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("test.yaml:" + std::to_string(first_bench_line + 2)), std::string::npos) << e;
  e = ErrorOf("bench:\n  dds: {domain_id: 300}\n");
  EXPECT_NE(e.find("bench.dds.domain_id: must be an integer in 0..232"), std::string::npos) << e;
  e = ErrorOf("bench:\n  dds: {domain_id: 2.5}\n");
  EXPECT_NE(e.find("bench.dds.domain_id"), std::string::npos) << e;
  e = ErrorOf("bench:\n  can: {environment: docker}\n");
  EXPECT_NE(e.find("bench.can.environment: must be one of: auto, host, split, all_in_guest "
                   "(got 'docker')"),
            std::string::npos)
      << e;
  e = ErrorOf("bench:\n  can: {backend: cannelloni, environment: split}\n");
  EXPECT_NE(e.find("bench.can.environment: split puts a vcan in user-mode Linux: it needs "
                   "backend socketcan"),
            std::string::npos)
      << e;
  e = ErrorOf("bench:\n  can: {interface: a_very_long_interface_name}\n");
  EXPECT_NE(e.find("bench.can.interface"), std::string::npos) << e;
  e = ErrorOf("bench:\n  dds: {qos_profiles: no/such.xml}\n");
  EXPECT_NE(e.find("bench.dds.qos_profiles: file not found"), std::string::npos) << e;
  e = ErrorOf("bench:\n  record: {batch_steps: 101}\n");
  EXPECT_NE(e.find("bench.record.batch_steps"), std::string::npos) << e;
  e = ErrorOf("bench:\n  supervision: {heartbeat_period_s: 1.0, silence_timeout_s: 1.5}\n");
  EXPECT_NE(e.find("bench.supervision.silence_timeout_s: must exceed two heartbeat periods"),
            std::string::npos)
      << e;
  e = ErrorOf("bench:\n  supervision: {start_attempts: 0}\n");
  EXPECT_NE(e.find("bench.supervision.start_attempts"), std::string::npos) << e;
  e = ErrorOf("bench:\n  supervision: {start_attempts: 1.5}\n");
  EXPECT_NE(e.find("bench.supervision.start_attempts"), std::string::npos) << e;
  e = ErrorOf("bench: 3\n");
  EXPECT_NE(e.find("bench: must be a mapping"), std::string::npos) << e;
}

// DDS-Security is off unless asked for; on needs the keys folder, which is relative to the
// config file like every path of the section.
TEST(BenchConfig, SecurityIsOffByDefaultAndOnNeedsItsKeysFolder) {
  EXPECT_FALSE(Parse("").dds.security);
  const BenchConfig on = Parse("bench:\n  dds: {security: on, security_keys: qos}\n");
  EXPECT_TRUE(on.dds.security);
  EXPECT_EQ(on.dds.security_keys, std::string(HGV_SOURCE_DIR) + "/config/qos");
  std::string e = ErrorOf("bench:\n  dds: {security: yes}\n");
  EXPECT_NE(e.find("bench.dds.security: must be one of: off, on (got 'yes')"), std::string::npos)
      << e;
  e = ErrorOf("bench:\n  dds: {security: on, security_keys: no/such/folder}\n");
  EXPECT_NE(e.find("bench.dds.security_keys: security is on but the keys folder"),
            std::string::npos)
      << e;
  // Off, a missing folder is no error: nothing reads it.
  EXPECT_FALSE(Parse("bench:\n  dds: {security: off, security_keys: no/such}\n").dds.security);
}

TEST(BenchConfig, ScheduleIsChainUnlessPipelinedIsAskedForAndNothingElse) {
  EXPECT_EQ(Parse("").realtime.schedule, Schedule::kChain);
  EXPECT_FALSE(Parse("").realtime.pipelined());
  const BenchConfig b = Parse("bench:\n  realtime: {schedule: pipelined}\n");
  EXPECT_EQ(b.realtime.schedule, Schedule::kPipelined);
  EXPECT_STREQ(ToString(b.realtime.schedule), "pipelined");
  EXPECT_STREQ(ToString(Schedule::kChain), "chain");
  const std::string e = ErrorOf("bench:\n  realtime: {schedule: overlapped}\n");
  EXPECT_NE(e.find("bench.realtime.schedule: must be one of: chain, pipelined (got 'overlapped')"),
            std::string::npos)
      << e;
}

TEST(BenchConfig, LockstepNeedsControlPeriodEqualToPlantStep) {
  const std::string scenario = std::regex_replace(
      Paper(), std::regex("control_period_s: [0-9.e-]+"), "control_period_s: 0.002");
  const std::string e = ErrorOf("", scenario);
  EXPECT_NE(e.find("steps.control_period_s must equal steps.plant_step_s"), std::string::npos) << e;
}

TEST(BenchConfig, FaultInjectionByTheBridgeRefusesWhatTheCommandPathCannotDo) {
  EXPECT_EQ(Parse("bench:\n  faults:\n    injection: bridge\n").faults.injection,
            FaultInjection::kBridge);
  // The paper's elevator fault replaced by a floating surface: the command path cannot do that;
  // a surface stuck where it is, it can.
  const auto elevator = [](const std::string& fault) {
    return std::regex_replace(Paper(),
                              std::regex("  elevator:\n    mode: gain_bias\n[^\n]*\n[^\n]*\n"),
                              "  elevator:\n" + fault);
  };
  const std::string floating =
      elevator("    mode: floating\n    t_start_s: 4.0\n    time_constant_s: 0.5\n");
  ASSERT_NE(floating, Paper());
  std::string e = ErrorOf("bench:\n  faults:\n    injection: bridge\n", floating);
  EXPECT_NE(e.find("bench.faults.injection: bridge cannot inject faults.elevator: mode floating"),
            std::string::npos)
      << e;
  EXPECT_EQ(ErrorOf("", floating), "") << "the servo emulator injects floating surfaces";
  const std::string stuck = elevator("    mode: stuck\n    t_start_s: 4.0\n");
  EXPECT_EQ(ErrorOf("bench:\n  faults:\n    injection: bridge\n", stuck), "");
  e = ErrorOf("bench:\n  actuator_path: plant\n  faults:\n    injection: bridge\n");
  EXPECT_NE(e.find("bench.faults.injection: bridge needs bench.actuator_path: can"),
            std::string::npos)
      << e;
  e = ErrorOf("bench:\n  faults:\n    injection: software\n");
  EXPECT_NE(e.find("bench.faults.injection: must be one of: servo_emulator, bridge"),
            std::string::npos)
      << e;
  e = ErrorOf("bench:\n  faults:\n    inject: bridge\n");
  EXPECT_NE(e.find("bench.faults.inject: unknown key"), std::string::npos) << e;
}

}  // namespace bench_config_test
}  // namespace hgv::bench
