// The CAN mapping and emulator config loaders (bench/config): the shipped file reads as its text
// says, and every bad input fails with a message that names the file, the line and the key.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "hgv/can/emulator_config.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/emulator_config_loader.h"
#include "hgv/units.h"
#include "support/files.h"

namespace hgv::can {
namespace config_test {

using config::ConfigError;
using config::LoadCanMappingFile;
using config::LoadEmulatorConfigFile;

const std::string kShipped = std::string(HGV_SOURCE_DIR) + "/config/can/emulated_servos.yaml";

using test::ReadText;

// Writes the shipped config with `from` replaced by `to` and returns the loader's error text.
std::string ErrorWith(const std::string& from, const std::string& to) {
  std::string text = ReadText(kShipped);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "";
  text.replace(at, from.size(), to);
  // One file per process: CTest runs the cases of this suite in parallel.
  const std::string path =
      ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_can_config_test.yaml";
  std::ofstream(path) << text;
  std::string error = "no error";
  try {
    LoadCanMappingFile(path);
    LoadEmulatorConfigFile(path);
  } catch (const ConfigError& e) {
    error = e.what();
  }
  std::remove(path.c_str());
  return error;
}

TEST(CanConfig, ShippedFileReadsAsWritten) {
  const CanMappingConfig c = LoadCanMappingFile(kShipped);
  EXPECT_EQ(c.bus.interface, "vcan0");
  EXPECT_EQ(c.e2e.profile, E2eProfile::kP11);
  EXPECT_EQ(c.e2e.data_id_mode, DataIdMode::kNibble);
  EXPECT_EQ(c.e2e.max_delta_counter, 2);
  EXPECT_DOUBLE_EQ(c.timing.heartbeat_timeout_s, 0.25);
  EXPECT_EQ(c.failsafe.mode, FailSafeMode::kHoldLast);
  EXPECT_EQ(c.servos[1].command.can_id, 0x111u);
  EXPECT_EQ(c.servos[2].feedback.can_id, 0x212u);
  EXPECT_EQ(c.servos[0].heartbeat.data_id, 0x510);
  EXPECT_EQ(c.servos[2].fault.can_id, 0x122u);
  EXPECT_DOUBLE_EQ(c.servos[0].command_max_deg, 30.0);
  EXPECT_DOUBLE_EQ(c.servos[0].feedback_min_deg, -35.0);
  // The defaults in code are the same protocol (README.md, DBC).
  const CanMappingConfig d = DefaultCanMapping();
  for (int i = 0; i < kSurfaceCount; ++i) {
    EXPECT_EQ(c.servos[i].command.can_id, d.servos[i].command.can_id);
    EXPECT_EQ(c.servos[i].feedback.data_id, d.servos[i].feedback.data_id);
    EXPECT_EQ(c.servos[i].heartbeat.can_id, d.servos[i].heartbeat.can_id);
    EXPECT_EQ(c.servos[i].fault.data_id, d.servos[i].fault.data_id);
  }
}

TEST(CanConfig, ShippedEmulatorSection) {
  const EmulatorConfig e = LoadEmulatorConfigFile(kShipped);
  EXPECT_EQ(e.clock, EmulatorClock::kLockstep);
  ASSERT_EQ(e.profiles.size(), 3u);
  EXPECT_EQ(FindProfile(e, "paper"), 1);
  // lambda_2 of eq. (42) at t = 6.5 s: 0.7 - 2.5/5 x 0.2 = 0.6.
  EXPECT_NEAR(e.profiles[1].faults[1].gain.At(6.5), 0.6, 1e-12);
  const auto& rudder = e.profiles[2].faults[2];
  EXPECT_EQ(rudder.mode, actuator::FaultMode::kGainBias);
  EXPECT_DOUBLE_EQ(rudder.gain.At(2.0), 0.5);
  EXPECT_NEAR(rudder.bias_rad.At(2.0), 2.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(e.params.rate_limit_radps, 200.0 * kDegToRad, 1e-12);
  EXPECT_EQ(e.step_window, 100);
}

TEST(CanConfig, ShippedRunStartModelCheckAndBusOff) {
  const CanMappingConfig c = LoadCanMappingFile(kShipped);
  EXPECT_TRUE(c.run_start.enabled);
  EXPECT_DOUBLE_EQ(c.run_start.tolerance_deg, 0.05);
  EXPECT_EQ(c.run_start.settle_commands, 10);
  EXPECT_EQ(c.run_start.max_commands, 3000);
  EXPECT_DOUBLE_EQ(c.servos[1].InitialDeg(), 0.0);  // neutral
  EXPECT_TRUE(c.model_check.enabled);
  EXPECT_FALSE(c.model_check.fatal);
  EXPECT_DOUBLE_EQ(c.timing.bus_off_confirm_s, 0.1);
}

struct BadCase {
  const char* from;
  const char* to;
  const char* key;  // must appear in the message
};

class CanConfigErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(CanConfigErrors, NameTheKey) {
  const BadCase& c = GetParam();
  const std::string error = ErrorWith(c.from, c.to);
  EXPECT_NE(error.find(c.key), std::string::npos) << error;
  EXPECT_NE(error.find("can_config_test.yaml"), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CanConfigErrors,
    ::testing::Values(
        BadCase{"command:   {id: 0x110", "command:   {id: 0x800", "servos.aileron.command.id"},
        BadCase{"feedback:  {id: 0x212, data_id: 0x412}", "feedback:  {id: 0x212, data_id: zz}",
                "servos.rudder.feedback.data_id"},
        BadCase{"feedback:  {id: 0x211", "feedbak:  {id: 0x211",
                "servos.elevator.feedback: missing required key (misspelt? not read yet here: "
                "fault, feedbak, heartbeat)"},
        BadCase{"heartbeat: {id: 0x712", "heartbeat: {id: 0x710", "already used by"},
        BadCase{"data_id: 0x312}", "data_id: 0x1312}", "servos.rudder.command.data_id"},
        BadCase{"profile: p11", "profile: p33", "e2e.profile"},
        BadCase{"max_delta_counter: 2", "max_delta_counter: 15", "e2e.max_delta_counter"},
        BadCase{"heartbeat_timeout_s: 0.25", "heartbeat_timeout_s: 0.01",
                "timing.heartbeat_timeout_s"},
        BadCase{"command_period_s: 0.001", "command_period_s: -1", "timing.command_period_s"},
        BadCase{"mode: hold_last", "mode: freeze", "failsafe.mode"},
        BadCase{"deflection_deg_per_bit: 0.01", "deflection_deg_per_bit: 0.0001",
                "command_range_deg"},
        BadCase{"command_range_deg: [-30, 30]", "command_range_deg: [30, -30]",
                "defaults.command_range_deg"},
        BadCase{"neutral_deg: 0", "neutral_deg: 40", "neutral_deg"},
        BadCase{"byte_order: little_endian", "byte_order: middle", "defaults.byte_order"},
        BadCase{"  rudder:\n    command:", "  ruder:\n    command:",
                "servos.rudder: missing required key (misspelt? not read yet here: ruder)"},
        BadCase{"bitrate_emulation_bps: 0", "bitrate_emulation_bps: 2000000",
                "bus.bitrate_emulation_bps"},
        BadCase{"fault_profile: none", "fault_profile: papre", "emulator.fault_profile"},
        BadCase{"clock: lockstep", "clock: sometimes", "emulator.clock"},
        BadCase{"gain: {before: 1, start: 0.5", "gain: {before: 1, start: 0",
                "emulator.fault_profiles[1].surfaces.rudder.gain"},
        BadCase{"mode: gain_bias", "mode: gain_bais",
                "emulator.fault_profiles[1].surfaces.rudder.mode"},
        // The scenario's fault checks (eq. (14): lambda in (0, 1]), not weaker ones.
        BadCase{"gain: {before: 1, start: 0.5", "gain: {before: 1, start: 1.5",
                "emulator.fault_profiles[1].surfaces.rudder.gain: lambda must lie in (0, 1]"},
        // A duplicate key is an error, wherever it is: yaml-cpp would answer with the first.
        BadCase{"gain: {before: 1, start: 0.5", "gain: {before: 1, start: 0.5, start: 7",
                "emulator.fault_profiles[1].surfaces.rudder.gain.start: duplicate key"},
        BadCase{"  latch: false", "  latch: false\n  latch: true", "failsafe.latch: duplicate key"},
        BadCase{"settle_commands: 10", "settle_commands: 5000", "run_start.settle_commands"},
        BadCase{"max_commands: 3000", "max_commands: 5", "run_start.max_commands"},
        BadCase{"tolerance_deg: 0.05             # each", "tolerance_deg: -1 #",
                "run_start.tolerance_deg"},
        BadCase{"  # initial_deg: 0", "  initial_deg: 31", "initial_deg"},
        BadCase{"  fatal: false", "  fatal: maybe", "model_check.fatal"},
        BadCase{"bus_off_confirm_s: 0.1", "bus_off_confirm_s: 0", "timing.bus_off_confirm_s"},
        BadCase{"neutral_deg: 0", "neutral_deg: .inf", "defaults.neutral_deg: must be finite"}),
    // Stable ctest names (gtest's default prints the parameter's pointers): index and key path.
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = "Case" + std::to_string(info.index) + "_";
      for (const char* c = info.param.key; *c != '\0' && *c != ':' && name.size() < 48; ++c) {
        name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
      }
      return name;
    });

TEST(CanConfig, MissingServoIsNamed) {
  const std::string path = ::testing::TempDir() + "/can_config_missing.yaml";
  std::ofstream(path) << "servos:\n  aileron:\n    command: {id: 0x110, data_id: 0x310}\n";
  try {
    LoadCanMappingFile(path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("servos.aileron.feedback: missing"), std::string::npos)
        << e.what();
  }
}

TEST(CanConfig, MissingFileIsNamed) {
  try {
    LoadCanMappingFile("/nonexistent/x.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
}

}  // namespace config_test
}  // namespace hgv::can
