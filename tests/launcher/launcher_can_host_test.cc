// The whole lockstep bench on the host, CAN included: plant, controller and bridge over DDS, the
// bridge and the servo emulator over CAN frames carried by UDP (cannelloni), which needs no
// SocketCAN. The scenario's faults injected by the bridge over DDS (fault_command, acknowledged on
// fault_ack) act exactly as configured: every surface is acknowledged with the configured profile,
// the sigmas match the model-in-the-loop runner's with the faults within 1 % (and are far from
// the healthy vehicle's), and agree with the servo emulator's own injection.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "hgv/mil/closed_loop.h"
#include "hgv/config/scenario_config.h"
#include "support/launcher_harness.h"

namespace hgv::test {
namespace launcher_can_host_test {

constexpr double kDurationS = 10.0;  // the faults start at 4 s and ramp until 9 s

std::string CannelloniBench(const std::string& injection) {
  return std::string("bench:\n  dds:\n    qos_profiles: ") + HGV_SOURCE_DIR +
         "/config/qos/hgv_qos.xml\n  can:\n    backend: cannelloni\n    mapping: " +
         HGV_SOURCE_DIR +
         "/config/can/emulated_servos.yaml\n  faults:\n    injection: " + injection + "\n";
}

struct Runs {
  std::string text, config;
  nlohmann::json bridge, servo;
  std::string bridge_output;
};

Runs BothInjections() {
  Runs result;
  {
    Runs* r = &result;
    const std::string dir = TestDir("can_host_faults");
    for (const std::string injection : {"bridge", "servo_emulator"}) {
      const std::string config = dir + "/" + injection + ".yaml";
      const std::string text =
          PaperVariant(kDurationS, "[proposed, baseline]", CannelloniBench(injection));
      WriteText(config, text);
      const LauncherRun run = RunLauncher(config, dir + "/" + injection);
      EXPECT_EQ(run.exit_code, 0) << run.output;
      const std::string summary = dir + "/" + injection + "/summary.json";
      nlohmann::json j = std::filesystem::exists(summary) ? nlohmann::json::parse(ReadText(summary))
                                                          : nlohmann::json::object();
      if (injection == "bridge") {
        r->text = text;
        r->config = config;
        r->bridge = j;
        r->bridge_output = run.output;
      } else {
        r->servo = j;
      }
    }
  }
  return result;
}

void ExpectEverySurfacesFaultAcknowledgedAsConfigured(const Runs& r) {
  ASSERT_TRUE(r.bridge.contains("controllers")) << r.bridge_output;
  EXPECT_EQ(r.bridge["fault_injection"], "bridge");
  EXPECT_EQ(r.bridge["can_backend"], "cannelloni");
  EXPECT_TRUE(r.bridge["complete"].get<bool>());
  EXPECT_NE(r.bridge_output.find("faults acknowledged by the bridge (command path): aileron "
                                 "gain_bias elevator gain_bias rudder gain_bias"),
            std::string::npos)
      << r.bridge_output;
  const bench::ScenarioConfig scenario = bench::ParseScenarioConfig(r.text, r.config);
  const char* names[3] = {"aileron", "elevator", "rudder"};
  for (const char* controller : {"proposed", "baseline"}) {
    const auto& fi = r.bridge["controllers"][controller]["bench"]["fault_injection"];
    ASSERT_TRUE(fi.contains("surfaces")) << fi.dump(1);
    for (int i = 0; i < 3; ++i) {
      const auto& s = fi["surfaces"][names[i]];
      EXPECT_TRUE(s["acknowledged"].get<bool>()) << s.dump();
      EXPECT_TRUE(s["accepted"].get<bool>()) << s.dump();
      EXPECT_EQ(s["applied"]["mode"], "gain_bias");
      // The acknowledged profile is the configured one, to the bit.
      EXPECT_EQ(s["applied"]["gain"]["start"].get<double>(), scenario.faults[i].gain.start_value);
      EXPECT_EQ(s["applied"]["gain"]["end"].get<double>(), scenario.faults[i].gain.end_value);
      EXPECT_EQ(s["applied"]["bias_rad"]["end"].get<double>(),
                scenario.faults[i].bias_rad.end_value);
      EXPECT_EQ(s["applied"]["bias_rad"]["t_start_s"].get<double>(),
                scenario.faults[i].bias_rad.t_start_s);
    }
  }
}

void ExpectModelInTheLoopSigmasWithFaults(const Runs& r) {
  ASSERT_TRUE(r.bridge.contains("controllers")) << r.bridge_output;
  const bench::ScenarioConfig faulty = bench::ParseScenarioConfig(r.text, r.config);
  bench::ScenarioConfig healthy = faulty;
  healthy.faults = {};
  for (bench::ControllerKind kind : faulty.controllers) {
    const char* name = bench::ToString(kind);
    bench::RunOptions o = bench::DefaultRunOptions(faulty, kind);
    o.record_history = false;
    const bench::RunResult with_faults = bench::RunClosedLoop(faulty, o);
    const bench::RunResult without = bench::RunClosedLoop(healthy, o);
    const auto& sigma = r.bridge["controllers"][name]["sigma_deg"];
    double largest_fault_effect = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double bench_sigma = sigma[i].get<double>();
      EXPECT_NEAR(bench_sigma / with_faults.sigma_deg[i], 1.0, 0.01) << name << " channel " << i;
      largest_fault_effect = std::max(
          largest_fault_effect, std::abs(without.sigma_deg[i] / with_faults.sigma_deg[i] - 1.0));
    }
    // The 1 % above tells faults applied from faults dropped only if they matter this much.
    EXPECT_GT(largest_fault_effect, 0.05) << name;
  }
}

void ExpectBridgeAndServoEmulatorInjectionAgree(const Runs& r) {
  ASSERT_TRUE(r.bridge.contains("controllers") && r.servo.contains("controllers"));
  EXPECT_EQ(r.servo["fault_injection"], "servo_emulator");
  EXPECT_FALSE(r.servo["controllers"]["proposed"]["bench"].contains("fault_injection"));
  for (const char* name : {"proposed", "baseline"}) {
    for (int i = 0; i < 3; ++i) {
      // Only where the 0.01 deg CAN quantization falls differs: before the fault (servo side)
      // or after it (bridge side).
      EXPECT_NEAR(r.bridge["controllers"][name]["sigma_deg"][i].get<double>() /
                      r.servo["controllers"][name]["sigma_deg"][i].get<double>(),
                  1.0, 0.01)
          << name << " channel " << i;
    }
  }
}

// One test, so that the four 10 s runs are made once (CTest runs every test in its own process).
TEST(LauncherCanHost, FaultsInjectedByTheBridgeActExactlyAsConfigured) {
  const Runs& r = BothInjections();
  {
    SCOPED_TRACE("acknowledgements");
    ExpectEverySurfacesFaultAcknowledgedAsConfigured(r);
  }
  {
    SCOPED_TRACE("against the model-in-the-loop runner");
    ExpectModelInTheLoopSigmasWithFaults(r);
  }
  {
    SCOPED_TRACE("bridge against servo emulator injection");
    ExpectBridgeAndServoEmulatorInjectionAgree(r);
  }
}

// A surface stuck where it is, injected on the command path: the bridge holds the position fed
// back at t_start, which is the model-in-the-loop runner's frozen position to within the CAN
// resolution (0.005 deg, half a bit). The run then equals the runner's with the surface stuck at
// that held position, within 1 %. (Against the runner's own frozen position the half bit shows:
// it moved the baseline's alpha sigma by 1.2 % here, whose sigma is only 0.07 deg.)
TEST(LauncherCanHost, StuckSurfaceOnTheCommandPathHoldsTheMeasuredPosition) {
  const std::string dir = TestDir("can_host_stuck");
  std::string text = PaperVariant(kDurationS, "[proposed, baseline]", CannelloniBench("bridge"));
  for (const char* surface : {"aileron", "elevator", "rudder"}) {
    const std::string with =
        std::string(surface) == "elevator" ? "mode: stuck\n    t_start_s: 4.0\n" : "mode: none\n";
    text = std::regex_replace(
        text, std::regex(std::string("  ") + surface + ":\n    mode: gain_bias\n[^\n]*\n[^\n]*\n"),
        std::string("  ") + surface + ":\n    " + with);
  }
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, text);
  const bench::ScenarioConfig stuck = bench::ParseScenarioConfig(text, config);
  ASSERT_EQ(stuck.faults[1].mode, actuator::FaultMode::kStuck);
  ASSERT_EQ(stuck.faults[0].mode, actuator::FaultMode::kNone);
  const LauncherRun run = RunLauncher(config, dir + "/out");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("elevator stuck"), std::string::npos) << run.output;
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/out/summary.json"));
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (bench::ControllerKind kind : stuck.controllers) {
    const char* name = bench::ToString(kind);
    // The held position: the bench's elevator deflection after t_start (column defl_elevator_deg).
    std::ifstream csv(dir + "/out/history_" + name + ".csv");
    std::string line;
    std::getline(csv, line);
    double held_deg = NAN;
    while (std::getline(csv, line)) {
      std::stringstream row(line);
      std::string cell;
      std::vector<double> v;
      while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
      if (v.size() > 18 && v[0] > 4.5) {
        held_deg = v[17];
        break;
      }
    }
    ASSERT_TRUE(std::isfinite(held_deg)) << name;

    bench::RunOptions o = bench::DefaultRunOptions(stuck, kind);
    const bench::RunResult mil = bench::RunClosedLoop(stuck, o);
    ASSERT_FALSE(mil.diverged);
    double frozen_rad = NAN;
    for (const auto& h : mil.history) {
      if (h.t_s > 4.5) {
        frozen_rad = h.deflection_rad[1];
        break;
      }
    }
    EXPECT_LE(std::abs(held_deg * kDeg - frozen_rad), 0.005 * kDeg + 1e-12)
        << name << ": held " << held_deg << " deg, frozen in MIL " << frozen_rad / kDeg;

    bench::ScenarioConfig at_held = stuck;
    at_held.faults[1].stuck_at_given_position = true;
    at_held.faults[1].stuck_position_rad = held_deg * kDeg;
    o.record_history = false;
    const bench::RunResult mil_held = bench::RunClosedLoop(at_held, o);
    bench::ScenarioConfig healthy = stuck;
    healthy.faults = {};
    const bench::RunResult free = bench::RunClosedLoop(healthy, o);
    const auto& sigma = j["controllers"][name]["sigma_deg"];
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(sigma[i].get<double>() / mil_held.sigma_deg[i], 1.0, 0.01)
          << name << " channel " << i;
    }
    // The comparison tells a stuck surface from a free one: alpha moves far more than 1 %.
    EXPECT_GT(std::abs(free.sigma_deg[1] / mil_held.sigma_deg[1] - 1.0), 0.05) << name;
  }
}

// Lockstep over the whole CAN chain is deterministic: the same config and seed twice give the same
// history to the last digit (the first second of the faults included).
TEST(LauncherCanHost, TwoLockstepRunsOverCanAreIdentical) {
  const std::string dir = TestDir("can_host_repeat");
  const std::string config = dir + "/scenario.yaml";
  WriteText(config, PaperVariant(5.0, "[proposed]", CannelloniBench("bridge")));
  const std::string history = ExpectTwoLockstepRunsIdentical(config, dir);
  ASSERT_NE(history, "");
  EXPECT_EQ(CsvRows(history), 500);
}

}  // namespace launcher_can_host_test
}  // namespace hgv::test
