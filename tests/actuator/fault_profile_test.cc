// Fault profiles against eqs. (41)-(43) of the paper evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "hgv/actuator/fault_profile.h"
#include "hgv/units.h"

namespace hgv::actuator {
namespace fault_profile_test {

struct PaperPoint {
  double t_s;
  double lambda[3];
  double rho_deg[3];
};

// Values hand-computed from the printed equations, e.g. lambda_1(6.5) = 0.7 - 2.5/5 * 0.3 = 0.55,
// rho_3(6.5) = 9 - 2.5/5 * 19 = -0.5.
const PaperPoint kPaperTable[] = {
    {0.0, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}},   {3.999, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}},
    {4.0, {0.7, 0.7, 0.7}, {5.0, -9.0, 9.0}},  {6.5, {0.55, 0.6, 0.6}, {7.0, 0.0, -0.5}},
    {9.0, {0.4, 0.5, 0.5}, {9.0, 9.0, -10.0}}, {12.0, {0.4, 0.5, 0.5}, {9.0, 9.0, -10.0}},
};

TEST(PaperFaults, MatchEquations41To43) {
  const auto faults = PaperFaults();
  for (const auto& point : kPaperTable) {
    for (int i = 0; i < 3; ++i) {
      const AppliedFault a = Evaluate(faults[i], point.t_s);
      EXPECT_NEAR(a.gain, point.lambda[i], 1e-12) << "surface " << i << " t=" << point.t_s;
      EXPECT_NEAR(a.bias_rad, point.rho_deg[i] * kDegToRad, 1e-12)
          << "surface " << i << " t=" << point.t_s;
      EXPECT_EQ(a.active, point.t_s >= 4.0);
    }
  }
}

TEST(PaperFaults, FaultyReferenceIsGainTimesCommandPlusBias) {
  const auto faults = PaperFaults();
  const double u = 2.0 * kDegToRad;
  // Elevator at 6.5 s: 0.6 * 2 deg + 0 deg.
  EXPECT_NEAR(FaultyReference(faults[1], u, 6.5), 0.6 * u, 1e-12);
  // Aileron at 12 s: 0.4 * 2 deg + 9 deg.
  EXPECT_NEAR(FaultyReference(faults[0], u, 12.0), 0.4 * u + 9.0 * kDegToRad, 1e-12);
}

TEST(PiecewiseRamp, StepWhenStartEqualsEnd) {
  const PiecewiseRamp step{0.0, 3.0, 3.0, 2.0, 2.0};
  EXPECT_EQ(step.At(1.999), 0.0);
  EXPECT_EQ(step.At(2.0), 3.0);
  EXPECT_EQ(step.At(100.0), 3.0);
}

TEST(Faults, HealthyIsIdentity) {
  const SurfaceFault none;
  EXPECT_EQ(FaultyReference(none, 0.123, 5.0), 0.123);
  EXPECT_FALSE(Evaluate(none, 5.0).active);
}

// The words are the config's and the reports' (paper.yaml, summary.json): written out here, not
// taken from the table under test.
TEST(Names, SurfacesBothWays) {
  const char* words[] = {"aileron", "elevator", "rudder"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_STREQ(SurfaceName(i), words[i]);
    EXPECT_EQ(ParseSurface(words[i]), i);
  }
  EXPECT_STREQ(SurfaceName(3), "unknown");
  EXPECT_STREQ(SurfaceName(-1), "unknown");
  EXPECT_FALSE(ParseSurface("flap").has_value());
  EXPECT_FALSE(ParseSurface("Rudder").has_value());  // words are exact
  EXPECT_FALSE(ParseSurface("unknown").has_value());
}

TEST(Names, FaultModesBothWays) {
  const std::pair<FaultMode, const char*> modes[] = {{FaultMode::kNone, "none"},
                                                     {FaultMode::kGainBias, "gain_bias"},
                                                     {FaultMode::kStuck, "stuck"},
                                                     {FaultMode::kFloating, "floating"}};
  for (const auto& [mode, word] : modes) {
    EXPECT_STREQ(FaultModeName(mode), word);
    EXPECT_EQ(ParseFaultMode(word), mode);
  }
  EXPECT_STREQ(FaultModeName(static_cast<FaultMode>(7)), "invalid");
  EXPECT_FALSE(ParseFaultMode("invalid").has_value());
  EXPECT_FALSE(ParseFaultMode("").has_value());
}

}  // namespace fault_profile_test
}  // namespace hgv::actuator
