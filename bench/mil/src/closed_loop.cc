#include "hgv/mil/closed_loop.h"

#include <cmath>
#include <utility>

#include "hgv/actuator/servo_model.h"
#include "hgv/loop/controller_stepper.h"
#include "hgv/loop/plant_stepper.h"
#include "hgv/config/loop_params.h"

namespace hgv::bench {

RunOptions DefaultRunOptions(const ScenarioConfig& config, ControllerKind controller) {
  RunOptions o;
  o.controller = controller;
  o.noise_seed = config.seed;
  o.uncertainty = config.uncertainty;
  return o;
}

RunResult RunClosedLoop(const ScenarioConfig& config, const RunOptions& options) {
  loop::PlantStepper plant(PlantParamsOf(config, options.noise_seed, options.uncertainty));
  loop::ControllerStepper controller(ControllerParamsOf(config), options.controller);
  const loop::DeltaTruth deltas(plant.truth(), config.vehicle, config.aero_validity);
  actuator::ActuatorSet actuators(config.servo, config.faults);
  actuators.Reset(Eigen::Vector3d::Zero());

  const double dt_c = config.steps.control_period_s;
  const long steps = std::lround(config.duration_s / dt_c);
  loop::RunRecorder record(options.controller,
                           {dt_c, options.history_period_s, options.record_history},
                           static_cast<std::uint64_t>(steps));

  plant::StateVector x = config.initial_state.x;
  Eigen::Vector3d deflection = actuators.positions_rad();
  Eigen::Vector3d answered = deflection;  // pipelined: the positions that answered u_{k-1}
  bool diverged = false;
  double diverged_at_s = -1.0;
  for (long k = 0; k < steps; ++k) {
    const double t = k * dt_c;
    const plant::AirData air = plant.AirData(x);
    const plant::Measurement m = plant.Measure(x, air);
    const control::ControllerOutput& out = controller.Step(static_cast<std::uint64_t>(k), m);
    record.AddStep(x.segment<3>(plant::kMu), controller.x1d(), out.command_rad,
                   plant.AeroClamped(x, air, deflection), out.non_finite_replaced);
    if (record.SampleDue(static_cast<std::uint64_t>(k))) {
      record.AddSample({t, x, controller.x1d(), m.attitude_rad, out.command_rad, deflection,
                         out.delta1_hat, out.delta3_hat, out.sliding_S,
                         actuators.applied_faults()},
                        plant.truth(), deltas);
    }
    const auto positions = [&actuators, &out](double tj, double h) {
      return actuators.Step(out.command_rad, tj, h);
    };
    bool inside = true;
    if (options.schedule == Schedule::kPipelined) {
      deflection = std::exchange(answered, actuators.Step(out.command_rad, t, dt_c));
      inside = plant.AdvanceHeld(t, x, deflection);
    } else {
      inside = plant.Advance(t, positions, x, deflection);
    }
    if (!inside) {
      diverged = true;
      diverged_at_s = t + dt_c;
      break;
    }
  }
  RunResult result = record.Result(actuators.saturation(), diverged, diverged_at_s);
  if (diverged) result.diverged_reason = loop::EnvelopeViolation(x);
  return result;
}

}  // namespace hgv::bench
