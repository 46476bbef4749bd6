// Values that parse but make no sense, from a hostile-config review: each is refused at load with
// the key path, the bound and what the bound protects, before anything is sized from it; values
// at the bound are still taken (the bounds are inclusive, and paper.yaml is well inside them).
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "hgv/config/scenario_config.h"
#include "support/files.h"

namespace hgv::bench {
namespace scenario_bounds_test {

std::string Paper() { return test::ReadText(std::string(HGV_SOURCE_DIR) + "/config/paper.yaml"); }

// paper.yaml with the first match of `pattern` replaced.
std::string Edit(const std::string& pattern, const std::string& replacement,
                 const std::string& text = Paper()) {
  const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                std::regex_constants::format_first_only);
  EXPECT_NE(edited, text) << "pattern not found: " << pattern;
  return edited;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseScenarioConfig(yaml, "hostile.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void ExpectRejected(const std::string& yaml, std::initializer_list<std::string> fragments) {
  const std::string msg = ErrorOf(yaml);
  ASSERT_FALSE(msg.empty()) << "accepted";
  for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg;
}

TEST(ScenarioBounds, RunawayDurationsAndStepsAreRefusedWithTheirBound) {
  // 1e12 s: the CLI died of bad_alloc sizing the history.
  ExpectRejected(Edit("  duration_s: 20.0", "  duration_s: 1e12"),
                 {"hostile.yaml:5: scenario.duration_s: must be in [0.001, 3600]", "got 1e+12"});
  ExpectRejected(Edit("  plant_step_s: 0.001 ", "  plant_step_s: 1e-9 "),
                 {"steps.plant_step_s", "[1e-06, 0.1]", "integration step"});
  // A differentiator substep of 1e-12 s: 1e9 Euler substeps in each 1 ms period.
  ExpectRejected(Edit("    max_substep_s: 0.0002 ", "    max_substep_s: 1e-12 "),
                 {"controller.differentiator.max_substep_s", "1000000000 substeps", "1000"});
}

TEST(ScenarioBounds, TheWorkARunImpliesIsBounded) {
  // 3600 s at 10 us: each value inside its own bound, 3.6e8 plant steps together.
  std::string text = Edit("  duration_s: 20.0", "  duration_s: 3600");
  text = Edit("  plant_step_s: 0.001 ", "  plant_step_s: 0.00001 ", text);
  ExpectRejected(text, {"scenario.duration_s", "360000000 plant steps", "100000000"});
  // The bound itself is taken: an hour at the paper's 1 ms step is 3.6e6 steps.
  EXPECT_EQ(ErrorOf(Edit("  duration_s: 20.0", "  duration_s: 3600")), "");
  ExpectRejected(Edit("  duration_s: 20.0", "  duration_s: 3600.5"), {"scenario.duration_s"});
}

TEST(ScenarioBounds, AbsurdPhysicsIsRefused) {
  // 1e-300 kg m^2 ran with 499 non-finite values replaced and exited 0.
  ExpectRejected(Edit("  Ixx_kgm2: 65.12", "  Ixx_kgm2: 1e-300"),
                 {"vehicle.Ixx_kgm2", "[0.001, 1e+10]", "moment of inertia", "got 1e-300"});
  // Each value plausible alone, but no rigid body: Ixx > Iyy + Izz = 494.52.
  ExpectRejected(Edit("  Ixx_kgm2: 65.12", "  Ixx_kgm2: 600"),
                 {"vehicle.Ixx_kgm2", "exceeds the sum of the other two", "494.52"});
  ExpectRejected(Edit("  mass_kg: 641.7", "  mass_kg: 0.001"), {"vehicle.mass_kg", "mass"});
  ExpectRejected(Edit("  V_mps: 3000.0", "  V_mps: 50"),
                 {"initial_state.V_mps", "[100, 10000]", "envelope"});
  ExpectRejected(Edit("  q_degps: 0.0", "  q_degps: 1e6"), {"initial_state.q_degps", "3600"});
  ExpectRejected(Edit("  alpha_deg: 2.0", "  alpha_deg: 95"), {"initial_state.alpha_deg", "90"});
}

TEST(ScenarioBounds, DuplicateKeysNameBothLines) {
  ExpectRejected(Edit("  mass_kg: 641.7\n", "  mass_kg: 641.7\n  mass_kg: 1.0\n"),
                 {"hostile.yaml:24: vehicle.mass_kg: duplicate key (first at line 23"});
}

}  // namespace scenario_bounds_test
}  // namespace hgv::bench
