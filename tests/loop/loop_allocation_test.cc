// The loop core's steps allocate nothing: a closed loop of PlantStepper (measure, advance with an
// actuator model in the substeps) and ControllerStepper, and the record's per-step accumulation,
// run with the global operator new replaced by a counting one (this executable only).
#include <gtest/gtest.h>

#include "hgv/actuator/servo_model.h"
#include "hgv/loop/controller_stepper.h"
#include "hgv/loop/plant_stepper.h"
#include "hgv/loop/run_record.h"
#include "loop_test_state.h"
#include "support/allocation_counter.h"

namespace hgv::loop {
namespace {

TEST(LoopAllocation, CounterSeesAnAllocation) {
  test::CountAllocations counter;
  void* p = ::operator new(16);  // a direct call, which the compiler may not elide
  const long n = counter.count();
  ::operator delete(p);
  EXPECT_EQ(n, 1);
}

TEST(LoopAllocation, PlantAndControllerStepsAndTheRecordAllocateNothing) {
  PlantParams plant_params;
  plant_params.control_period_s = 0.002;  // two substeps
  PlantStepper plant(plant_params);
  ControllerParams controller_params;
  controller_params.reference = control::PaperReferenceProfile();
  controller_params.control_period_s = plant_params.control_period_s;
  ControllerStepper controller(controller_params, bench::ControllerKind::kProposed);
  actuator::ActuatorSet actuators(actuator::ServoParams{}, {});
  RunRecorder record(bench::ControllerKind::kProposed, {0.002, 0.01, false}, 0);
  MeasuredSaturation saturation(actuator::ServoParams{}, 0.002, {0.0, 0.0, 0.0});

  plant::StateVector x = PaperInitialState();
  Eigen::Vector3d deflection = Eigen::Vector3d::Zero();
  const double dt = plant_params.control_period_s;
  long allocations = 0;
  bool inside = true;
  {
    test::CountAllocations counter;
    for (std::uint64_t k = 0; k < 1500 && inside; ++k) {  // through the reference's first step
      const plant::AirData air = plant.AirData(x);
      const plant::Measurement m = plant.Measure(x, air);
      const control::ControllerOutput& out = controller.Step(k, m);
      record.AddStep(x.segment<3>(plant::kMu), controller.x1d(), out.command_rad,
                     plant.AeroClamped(x, air, deflection), out.non_finite_replaced);
      saturation.Add(k, deflection);
      inside = plant.Advance(
          k * dt, [&](double t_s, double h_s) { return actuators.Step(out.command_rad, t_s, h_s); },
          x, deflection);
    }
    allocations = counter.count();
  }
  EXPECT_TRUE(inside);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(record.control_steps(), 1500u);
  EXPECT_NE(deflection, Eigen::Vector3d::Zero());  // the loop did act
}

}  // namespace
}  // namespace hgv::loop
