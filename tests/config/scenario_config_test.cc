// The scenario loader: config/paper.yaml carries NOTES.md's defaults, and every kind of bad input
// is rejected with a message naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"
#include "hgv/units.h"
#include "support/files.h"

namespace hgv::bench {
namespace scenario_config_test {

constexpr double kDeg = kDegToRad;
const std::string kPaper = std::string(HGV_SOURCE_DIR) + "/config/paper.yaml";

std::string PaperText() {
  return test::ReadText(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
}

// Replaces the first match of `pattern` in the paper config.
std::string Edit(const std::string& pattern, const std::string& replacement) {
  const std::string text = PaperText();
  const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                std::regex_constants::format_first_only);
  EXPECT_NE(edited, text) << "pattern not found: " << pattern;
  return edited;
}

// Expects ParseScenarioConfig to throw a ConfigError whose message contains every fragment.
void ExpectRejected(const std::string& yaml, std::initializer_list<std::string> fragments) {
  try {
    ParseScenarioConfig(yaml, "test.yaml");
    FAIL() << "accepted a bad config";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg;
  }
}

TEST(ScenarioConfig, PaperFileCarriesNotesDefaults) {
  const ScenarioConfig c = LoadScenarioConfig(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml");
  EXPECT_EQ(c.name, "paper");
  EXPECT_DOUBLE_EQ(c.duration_s, 20.0);
  EXPECT_DOUBLE_EQ(c.initial_state.x[plant::kH], 30000.0);
  EXPECT_DOUBLE_EQ(c.initial_state.x[plant::kV], 3000.0);
  EXPECT_NEAR(c.initial_state.x[plant::kAlpha], 2.0 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(c.vehicle.mass_kg, 641.7);
  EXPECT_DOUBLE_EQ(c.uncertainty.Cm_factor, 1.2);
  EXPECT_DOUBLE_EQ(c.uncertainty.mass_factor, 0.8);
  EXPECT_DOUBLE_EQ(c.steps.plant_step_s, 0.001);
  EXPECT_NEAR(c.servo.rate_limit_radps, 200.0 * kDeg, 1e-12);
  // Eq. (41): lambda_1 ramps 0.7 -> 0.4 over [4, 9] s, rho_1 5 -> 9 deg.
  EXPECT_DOUBLE_EQ(c.faults[0].gain.start_value, 0.7);
  EXPECT_DOUBLE_EQ(c.faults[0].gain.end_value, 0.4);
  EXPECT_NEAR(c.faults[2].bias_rad.end_value, -10.0 * kDeg, 1e-12);
  EXPECT_NEAR(c.noise.attitude_std_rad, 0.1 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(c.gains.r2, 0.8);
  EXPECT_EQ(c.gains.r1_rule, control::R1Rule::kHomogeneous);  // NOTES.md erratum 13
  EXPECT_DOUBLE_EQ(c.gains.observer.l6, 4.0);
  ASSERT_EQ(c.reference.channel[0].size(), 4u);
  EXPECT_NEAR(c.reference.channel[0][1].value_rad, 10.0 * kDeg, 1e-15);
  ASSERT_EQ(c.controllers.size(), 2u);
  EXPECT_DOUBLE_EQ(c.monte_carlo.Iyy.min, 0.8);
  EXPECT_EQ(c.monte_carlo.runs, 200);  // the headline's paired runs (issue 13: at least 200)
}

TEST(ScenarioConfig, MonteCarloRunsAreCounted) {
  ExpectRejected(Edit("  runs: 200", "  runs: 0"), {"monte_carlo.runs", "1..100000"});
  ExpectRejected(Edit("  runs: 200", "  runs: -3"), {"monte_carlo.runs"});
}

TEST(ScenarioConfig, MissingKeyIsNamed) {
  ExpectRejected(Edit("  Iyy_kgm2: 247.26\n", ""), {"vehicle.Iyy_kgm2", "missing"});
}

TEST(ScenarioConfig, UnknownKeyIsNamed) {
  ExpectRejected(Edit("  eta1: 2.0", "  eta1: 2.0\n  eta_1: 2.0"),
                 {"controller.eta_1", "unknown key"});
  ExpectRejected(Edit("scenario:", "scenari0: {}\nscenario:"), {"scenari0", "unknown key"});
}

TEST(ScenarioConfig, WrongTypeIsNamedWithLine) {
  ExpectRejected(Edit("  V_mps: 3000.0", "  V_mps: fast"),
                 {"initial_state.V_mps", "expected a number", "'fast'", "test.yaml:"});
  ExpectRejected(Edit("  enabled: true", "  enabled: maybe"), {"noise.enabled", "true or false"});
}

TEST(ScenarioConfig, GainsViolatingCondition23AreRejected) {
  // l3 > 4 L1 is violated with L1 = 1.0 and l3 = 3.
  ExpectRejected(Edit("    l3: 5.0", "    l3: 3.0"), {"controller.observer.l3"});
  // l4 > sqrt(2 l6): sqrt(8) = 2.83 > 2.
  ExpectRejected(Edit("    l4: 6.0", "    l4: 2.0"), {"controller.observer.l4"});
}

TEST(ScenarioConfig, NonPositiveStepIsRejected) {
  ExpectRejected(Edit("  plant_step_s: 0.001", "  plant_step_s: 0.0"),
                 {"steps.plant_step_s", "must be in [1e-06, 0.1]"});
  ExpectRejected(Edit("  control_period_s: 0.001", "  control_period_s: -0.002"),
                 {"steps.control_period_s"});
  ExpectRejected(Edit("  control_period_s: 0.001", "  control_period_s: 0.0015"),
                 {"steps.control_period_s", "multiple"});
}

TEST(ScenarioConfig, BadFaultsAndSchedulesAreRejected) {
  ExpectRejected(Edit("    mode: gain_bias", "    mode: broken"),
                 {"faults.aileron.mode", "broken"});
  ExpectRejected(Edit("start: 0.7, end: 0.4", "start: 1.7, end: 0.4"), {"faults.aileron.gain"});
  ExpectRejected(Edit("\\[2.0, 10.0\\]", "[-1.0, 10.0]"), {"reference.mu_deg[1]", "increase"});
  ExpectRejected(Edit("controllers: \\[proposed, baseline\\]", "controllers: [proposed, pid]"),
                 {"controllers", "pid"});
}

TEST(ScenarioConfig, ControlPeriodsOfTwoAndFiveMillisecondsAreAccepted) {
  for (const char* period : {"0.002", "0.005"}) {
    const ScenarioConfig c = ParseScenarioConfig(
        Edit("  control_period_s: 0.001", std::string("  control_period_s: ") + period), "t.yaml");
    EXPECT_DOUBLE_EQ(c.steps.control_period_s, std::stod(period));
  }
}

// A file that extends paper.yaml and states `differences`, parsed as t.yaml beside paper.yaml.
ScenarioConfig Extending(const std::string& differences) {
  return ParseScenarioConfig("extends: paper.yaml\n" + differences,
                             std::string(HGV_SOURCE_DIR) + "/config/t.yaml");
}

std::string ErrorExtending(const std::string& differences) {
  try {
    Extending(differences);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioConfig, PaperExponentRuleNeedsR2BelowTwoThirds) {
  // r2 = 0.8 by the printed rule: r1 = 1.6/1.2 = 1.333, outside the proof of (34).
  ExpectRejected(
      Edit("  r1_rule: homogeneous", "  r1_rule: paper"),
      {"test.yaml", "controller.r1_rule = paper", "r1 = 2 r2/(2 - r2) = 1.33", "0 < r1 < 1"});
  // r2 = 0.6: r1 = 1.2/1.4 = 0.857, accepted.
  const ScenarioConfig c = Extending("controller: {r1_rule: paper, r2: 0.6}\n");
  EXPECT_NEAR(c.gains.r1(), 6.0 / 7.0, 1e-15);
}

TEST(ScenarioConfig, ExtendsMergesMappingsAndReplacesListsAndScalars) {
  const ScenarioConfig base = LoadScenarioConfig(kPaper);
  const ScenarioConfig c =
      Extending("scenario: {duration_s: 2.5}\ncontrollers: [baseline]\nvehicle: {mass_kg: 600}\n");
  EXPECT_EQ(c.name, base.name);  // the rest of scenario: comes from paper.yaml
  EXPECT_EQ(c.duration_s, 2.5);
  EXPECT_EQ(c.seed, base.seed);
  EXPECT_EQ(c.vehicle.mass_kg, 600.0);
  EXPECT_EQ(c.vehicle.Iyy_kgm2, base.vehicle.Iyy_kgm2);
  ASSERT_EQ(c.controllers.size(), 1u);  // the list replaces paper.yaml's two
  EXPECT_EQ(c.controllers[0], ControllerKind::kBaseline);
  EXPECT_EQ(c.faults[1].gain.start_value, base.faults[1].gain.start_value);
}

TEST(ScenarioConfig, PaperRealtimeIsPaperPlusItsBenchSection) {
  const ScenarioConfig base = LoadScenarioConfig(kPaper);
  const ScenarioConfig rt =
      LoadScenarioConfig(std::string(HGV_SOURCE_DIR) + "/config/paper-realtime.yaml");
  EXPECT_EQ(rt.name, base.name);
  EXPECT_EQ(rt.duration_s, base.duration_s);
  EXPECT_EQ(rt.gains.k1, base.gains.k1);
  EXPECT_EQ(rt.reference.channel[1].size(), base.reference.channel[1].size());
  EXPECT_TRUE(ParseBenchConfig(rt).realtime_mode());
}

TEST(ScenarioConfig, ExtendsErrorsNameTheFileThatHoldsTheValue) {
  // A key paper.yaml does not allow is unknown in the extending file too.
  std::string e = ErrorExtending("vehicle:\n  mass_kgg: 600\n");
  EXPECT_NE(e.find("t.yaml:3: vehicle.mass_kgg: unknown key"), std::string::npos) << e;
  e = ErrorExtending("vehicle:\n  mass_kg: -1\n");
  EXPECT_NE(e.find("t.yaml:3: vehicle.mass_kg: must be in [1, 1e+07]"), std::string::npos) << e;
  // A value missing from both names the key; a base that does not exist names the base.
  e = ErrorExtending("faults: {aileron: {mode: stuck}}\n");
  EXPECT_NE(e.find("faults.aileron.t_start_s: missing"), std::string::npos) << e;
}

TEST(ScenarioConfig, MissingBaseIsNamed) {
  ExpectRejected("extends: no_such_base.yaml\n", {"test.yaml:1: extends:", "no_such_base.yaml"});
}

TEST(ScenarioConfig, SyntaxErrorAndMissingFile) {
  ExpectRejected("scenario: [unclosed", {"test.yaml", "syntax"});
  EXPECT_THROW(LoadScenarioConfig("/nonexistent/x.yaml"), ConfigError);
}

}  // namespace scenario_config_test
}  // namespace hgv::bench
