// The plant step against independent values: one RK4 step written out by hand on the model's
// derivatives, the substeps' times, the envelope's edges, the model's refusal, the measurement and
// the aero-fit clamp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hgv/loop/plant_stepper.h"
#include "hgv/units.h"
#include "loop_test_state.h"

namespace hgv::loop {
namespace plant_stepper_test {

PlantParams Params(double plant_step_s, double control_period_s) {
  PlantParams p;
  p.noise.enabled = false;
  p.plant_step_s = plant_step_s;
  p.control_period_s = control_period_s;
  return p;
}

TEST(Envelope, EdgesAreInsideAndJustBeyondIsDiverged) {
  const plant::StateVector x0 = PaperInitialState();
  EXPECT_FALSE(Diverged(x0));
  struct Edge {
    int index;
    double at_edge, beyond;
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (const Edge& e : {Edge{plant::kAlpha, 0.5 * kPi, std::nextafter(0.5 * kPi, inf)},
                        Edge{plant::kAlpha, -0.5 * kPi, std::nextafter(-0.5 * kPi, -inf)},
                        Edge{plant::kBeta, 0.5 * kPi, std::nextafter(0.5 * kPi, inf)},
                        Edge{plant::kMu, kPi, std::nextafter(kPi, inf)},
                        Edge{plant::kMu, -kPi, std::nextafter(-kPi, -inf)},
                        Edge{plant::kH, 0.0, -1e-9}, Edge{plant::kV, 100.0, 99.999}}) {
    plant::StateVector x = x0;
    x[e.index] = e.at_edge;
    EXPECT_FALSE(Diverged(x)) << "state " << e.index << " at " << e.at_edge;
    x[e.index] = e.beyond;
    EXPECT_TRUE(Diverged(x)) << "state " << e.index << " at " << e.beyond;
  }
  plant::StateVector x = x0;
  x[plant::kGamma] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(Diverged(x));
}

// The report names the limit broken, one per state checked, and nothing inside the envelope.
TEST(Envelope, ViolationNamesTheLimitBroken) {
  const plant::StateVector x0 = PaperInitialState();
  EXPECT_EQ(EnvelopeViolation(x0), nullptr);
  struct Case {
    int index;
    double value;
    std::string reason;
  };
  for (const Case& c : {Case{plant::kAlpha, 1.6, "|alpha| > 90 deg"},
                        Case{plant::kBeta, -1.6, "|beta| > 90 deg"},
                        Case{plant::kMu, 3.2, "|mu| > 180 deg"}, Case{plant::kH, -1.0, "altitude < 0 m"},
                        Case{plant::kV, 50.0, "V < 100 m/s"},
                        Case{plant::kQ, std::numeric_limits<double>::infinity(),
                             "a state is not finite"}}) {
    plant::StateVector x = x0;
    x[c.index] = c.value;
    ASSERT_NE(EnvelopeViolation(x), nullptr) << c.reason;
    EXPECT_EQ(std::string(EnvelopeViolation(x)), c.reason);
  }
}

TEST(PlantStepper, OneStepIsRk4OnTheModelsDerivatives) {
  const double h = 0.001;
  const PlantStepper stepper(Params(h, h));
  const plant::HgvModel model(plant::VehicleParams{}, plant::ModelUncertainty{});
  const plant::StateVector x0 = PaperInitialState();
  const Eigen::Vector3d d(0.01, -0.02, 0.005);

  // Classical RK4 by hand: x1 = x0 + h/6 (k1 + 2 k2 + 2 k3 + k4).
  const plant::StateVector k1 = model.Derivatives(x0, d);
  const plant::StateVector k2 = model.Derivatives(x0 + 0.5 * h * k1, d);
  const plant::StateVector k3 = model.Derivatives(x0 + 0.5 * h * k2, d);
  const plant::StateVector k4 = model.Derivatives(x0 + h * k3, d);
  const plant::StateVector expected = x0 + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

  plant::StateVector x = x0;
  Eigen::Vector3d deflection = d;
  ASSERT_TRUE(stepper.AdvanceHeld(0.0, x, deflection));
  EXPECT_EQ(deflection, d);
  for (int i = 0; i < plant::kStateSize; ++i) {
    EXPECT_NEAR(x[i], expected[i], 1e-12 * (1.0 + std::abs(expected[i]))) << "state " << i;
  }
  EXPECT_NE(x, x0);  // the step moved the state
}

TEST(PlantStepper, SubstepsAskForThePositionsAtEachSubstepTime) {
  const PlantStepper stepper(Params(0.001, 0.004));  // four substeps per control step
  std::vector<double> times;
  plant::StateVector x = PaperInitialState();
  Eigen::Vector3d deflection = Eigen::Vector3d::Zero();
  const auto positions = [&times](double t_s, double h_s) {
    times.push_back(t_s);
    EXPECT_DOUBLE_EQ(h_s, 0.001);
    return Eigen::Vector3d(0.001 * times.size(), 0.0, 0.0);
  };
  ASSERT_TRUE(stepper.Advance(1.0, positions, x, deflection));
  ASSERT_EQ(times.size(), 4u);
  for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(times[j], 1.0 + 0.001 * j);
  EXPECT_DOUBLE_EQ(deflection[0], 0.004);  // the last substep's positions are kept
}

TEST(PlantStepper, ModelRefusalStopsTheRunAndKeepsTheLastAcceptedState) {
  const PlantStepper stepper(Params(0.001, 0.001));
  plant::StateVector x = PaperInitialState();
  x[plant::kBeta] = 0.5 * kPi;  // sec(beta) of eq. (3) is singular here: the model throws
  const plant::StateVector before = x;
  Eigen::Vector3d deflection = Eigen::Vector3d::Zero();
  EXPECT_FALSE(stepper.AdvanceHeld(0.0, x, deflection));
  EXPECT_EQ(x, before);
}

TEST(PlantStepper, StepIntoTheEnvelopesEdgeStopsTheRun) {
  const PlantStepper stepper(Params(0.001, 0.001));
  plant::StateVector x = PaperInitialState();
  x[plant::kV] = 100.0;  // at the edge; the drag of one step takes it below
  Eigen::Vector3d deflection = Eigen::Vector3d::Zero();
  EXPECT_FALSE(stepper.AdvanceHeld(0.0, x, deflection));
  EXPECT_LT(x[plant::kV], 100.0);
}

TEST(PlantStepper, NoiselessMeasurementIsTheTrueState) {
  PlantStepper stepper(Params(0.001, 0.001));
  const plant::StateVector x = PaperInitialState();
  const plant::Measurement m = stepper.Measure(x, stepper.AirData(x));
  EXPECT_EQ(m.attitude_rad, x.segment<3>(plant::kMu));
  EXPECT_EQ(m.body_rates_radps, x.segment<3>(plant::kP));
  EXPECT_DOUBLE_EQ(m.air_data.V_mps, 3000.0);
}

TEST(PlantStepper, AeroClampOutsideTheFitsValidity) {
  const PlantStepper stepper(Params(0.001, 0.001));
  plant::StateVector x = PaperInitialState();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  EXPECT_FALSE(stepper.AeroClamped(x, stepper.AirData(x), zero));
  x[plant::kAlpha] = 15.0 * kDegToRad;  // the fits hold up to alpha 12 deg
  EXPECT_TRUE(stepper.AeroClamped(x, stepper.AirData(x), zero));
  x[plant::kAlpha] = 2.0 * kDegToRad;
  EXPECT_TRUE(
      stepper.AeroClamped(x, stepper.AirData(x), Eigen::Vector3d(0.0, 25.0 * kDegToRad, 0.0)));
}

}  // namespace plant_stepper_test
}  // namespace hgv::loop
