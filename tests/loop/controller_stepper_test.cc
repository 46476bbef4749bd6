// The controller step against a second, hand-wired loop on the controller library: the same
// reference, the same law, the observers on for the proposed controller and off for the baseline.
#include <gtest/gtest.h>

#include "hgv/controller/ftc_controller.h"
#include "hgv/controller/reference_generator.h"
#include "hgv/loop/controller_stepper.h"
#include "hgv/plant/hgv_model.h"
#include "loop_test_state.h"

namespace hgv::loop {
namespace controller_stepper_test {

// A measurement sequence that moves: the initial state with a slow bank and pitch drift.
plant::Measurement MeasurementAt(int k) {
  const plant::StateVector x = PaperInitialState();
  const plant::HgvModel model(plant::VehicleParams{}, plant::ModelUncertainty{});
  plant::Measurement m;
  m.attitude_rad = x.segment<3>(plant::kMu) + Eigen::Vector3d(1e-4 * k, -2e-5 * k, 1e-6 * k);
  m.body_rates_radps = Eigen::Vector3d(1e-3, -5e-4, 0.0);
  m.air_data = model.ComputeAirData(x);
  return m;
}

class ControllerStepperPerKind : public ::testing::TestWithParam<bench::ControllerKind> {};

TEST_P(ControllerStepperPerKind, EqualsTheControllerAndReferenceRunByHand) {
  const bench::ControllerKind kind = GetParam();
  ControllerParams params;
  params.reference = control::PaperReferenceProfile();
  params.control_period_s = 0.001;
  ControllerStepper stepper(params, kind);

  control::ControllerGains gains = params.gains;
  gains.use_observer = kind == bench::ControllerKind::kProposed;
  control::FtcController controller(gains, params.vehicle, params.aero_validity);
  control::ReferenceGenerator reference(params.reference);
  const double dt = params.control_period_s;

  for (int k = 0; k < 3000; ++k) {  // past the reference's first step at 1 s
    const plant::Measurement m = MeasurementAt(k);
    const control::Reference r = reference.current();
    const control::ControllerOutput& expected =
        controller.Step({m.attitude_rad, m.body_rates_radps, m.air_data, r}, dt);
    reference.Step(k * dt, dt);

    const control::ControllerOutput& out = stepper.Step(static_cast<std::uint64_t>(k), m);
    ASSERT_EQ(out.command_rad, expected.command_rad) << "step " << k;
    ASSERT_EQ(out.delta1_hat, expected.delta1_hat) << "step " << k;
    ASSERT_EQ(out.delta3_hat, expected.delta3_hat) << "step " << k;
    ASSERT_EQ(stepper.x1d(), r.x1d) << "step " << k;  // r_k, not r_{k+1}
  }
  EXPECT_NE(stepper.x1d(), Eigen::Vector3d::Zero());  // the reference did move
  if (kind == bench::ControllerKind::kBaseline) {
    EXPECT_EQ(stepper.Step(3000, MeasurementAt(3000)).delta1_hat, Eigen::Vector3d::Zero());
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, ControllerStepperPerKind,
                         ::testing::Values(bench::ControllerKind::kProposed,
                                           bench::ControllerKind::kBaseline));

}  // namespace controller_stepper_test
}  // namespace hgv::loop
