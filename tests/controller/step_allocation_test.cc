// The control-loop step allocates nothing: FtcController::Step and ReferenceGenerator::Step are
// run with the global operator new replaced by a counting one (tests/support/allocation_counter,
// this executable only).
#include <limits>

#include <gtest/gtest.h>

#include "hgv/controller/ftc_controller.h"
#include "hgv/controller/reference_generator.h"
#include "support/allocation_counter.h"
#include "support/dz2_source_names.h"

namespace hgv::control {
namespace {

using test::CountAllocations;

TEST(StepAllocation, CounterSeesAnAllocation) {
  // The harness itself must be able to fail.
  CountAllocations counter;
  void* p = ::operator new(16);  // a direct call, which the compiler may not elide
  const long n = counter.count();
  ::operator delete(p);
  EXPECT_EQ(n, 1);
}

class StepAllocationPerSource : public ::testing::TestWithParam<Dz2Source> {};

TEST_P(StepAllocationPerSource, ControllerAndReferenceStepsAllocateNothing) {
  struct Config {
    bool use_observer;
    double observer_substep_s;
  };
  for (const Config& config : {Config{true, 0.0}, Config{true, 2.5e-4}, Config{false, 0.0}}) {
    const bool use_observer = config.use_observer;
    ControllerGains g;
    g.dz2_source = GetParam();
    g.use_observer = use_observer;
    g.observer.max_substep_s = config.observer_substep_s;
    FtcController controller(g, plant::VehicleParams{});
    ReferenceGenerator reference(PaperReferenceProfile());
    ControllerInput in;
    in.attitude_rad = Eigen::Vector3d(0.0, 0.035, 0.0);
    in.body_rates_radps = Eigen::Vector3d(0.01, 0.0, -0.01);
    in.air_data = plant::AirData{82.8e3, 9.94, 3000.0, 0.0};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double dt = 1e-3;
    long allocations = 0;
    {
      CountAllocations counter;
      for (int k = 0; k < 3000; ++k) {  // through the alpha and mu command switches
        in.reference = reference.Step(k * dt, dt);
        in.attitude_rad[1] = (k % 97 == 0) ? nan : 0.035 + 1e-6 * k;
        in.air_data.dynamic_pressure_Pa = (k % 500 == 250) ? 0.0 : 82.8e3;  // singular b
        controller.Step(in, dt);
      }
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << "use_observer = " << use_observer << ", observer substep "
                              << config.observer_substep_s;
    EXPECT_GT(controller.output().non_finite_replaced, 0u);
    EXPECT_GT(controller.output().singular_b_held, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(All, StepAllocationPerSource, test::kAllDz2Sources,
                         test::Dz2SourceTestName);

}  // namespace
}  // namespace hgv::control
