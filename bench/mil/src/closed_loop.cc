#include "hgv/mil/closed_loop.h"

#include <cmath>
#include <stdexcept>

#include "hgv/actuator/servo_model.h"
#include "hgv/loop/run_metrics.h"
#include "hgv/controller/ftc_controller.h"
#include "hgv/controller/reference_generator.h"
#include "hgv/plant/hgv_model.h"
#include "hgv/plant/measurement.h"
#include "hgv/plant/rk4.h"

namespace hgv::bench {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Outside this envelope the model (and the aero fits) mean nothing: the run is stopped and marked.
bool Diverged(const plant::StateVector& x) {
  if (!x.allFinite()) return true;
  return std::abs(x[plant::kAlpha]) > 0.5 * kPi || std::abs(x[plant::kBeta]) > 0.5 * kPi ||
         std::abs(x[plant::kMu]) > kPi || x[plant::kH] < 0.0 || x[plant::kV] < 100.0;
}

// Delta_3 "as the observer sees it", for the plots: the part of dx2/dt the nominal model does not
// explain, mapped by g1 (Delta_3 = g1 Delta_2, eq. (16)-(18)): model mismatch, actuator faults and
// the actuator lag together.
Eigen::Vector3d TrueDelta3(const plant::HgvModel& truth, const plant::HgvModel& nominal,
                           const control::FtcController& controller, const plant::StateVector& x,
                           const Eigen::Vector3d& deflection_rad, const Eigen::Vector3d& command_rad) {
  const Eigen::Vector3d x2_dot_true = truth.Derivatives(x, deflection_rad).segment<3>(plant::kP);
  const Eigen::Vector3d x2_dot_nominal =
      nominal.Derivatives(x, Eigen::Vector3d::Zero()).segment<3>(plant::kP);
  const plant::AirData air = truth.ComputeAirData(x);
  const Eigen::Matrix3d g2 = controller.G2(air, x[plant::kAlpha]);
  const Eigen::Matrix3d g1 = control::FtcController::G1(x[plant::kAlpha], x[plant::kBeta]);
  return g1 * (x2_dot_true - x2_dot_nominal - g2 * command_rad);
}

}  // namespace

RunOptions DefaultRunOptions(const ScenarioConfig& config, ControllerKind controller) {
  RunOptions o;
  o.controller = controller;
  o.noise_seed = config.seed;
  o.uncertainty = config.uncertainty;
  return o;
}

RunResult RunClosedLoop(const ScenarioConfig& config, const RunOptions& options) {
  const plant::HgvModel truth(config.vehicle, options.uncertainty, config.aero_validity);
  const plant::HgvModel nominal(config.vehicle, plant::ModelUncertainty{}, config.aero_validity);
  plant::MeasurementNoise noise(config.noise, options.noise_seed);
  control::ReferenceGenerator reference(config.reference);
  control::ControllerGains gains = config.gains;
  gains.use_observer = options.controller == ControllerKind::kProposed;
  control::FtcController controller(gains, config.vehicle, config.aero_validity);
  actuator::ActuatorSet actuators(config.servo, config.faults);
  actuators.Reset(Eigen::Vector3d::Zero());

  const double dt_c = config.steps.control_period_s;
  const double h = config.steps.plant_step_s;
  const int substeps = static_cast<int>(std::lround(dt_c / h));
  const long steps = std::lround(config.duration_s / dt_c);
  const long record_every = std::max(1L, std::lround(options.history_period_s / dt_c));

  RunResult result;
  result.controller = options.controller;
  if (options.record_history) result.history.reserve(steps / record_every + 2);

  SigmaAccumulator sigma;
  plant::StateVector x = config.initial_state.x;
  Eigen::Vector3d deflection = actuators.positions_rad();

  for (long k = 0; k < steps; ++k) {
    const double t = k * dt_c;
    const plant::AirData air = truth.ComputeAirData(x);
    const plant::Measurement m = noise.Measure(x, air);
    const control::Reference& r = reference.current();
    const control::ControllerInput input{m.attitude_rad, m.body_rates_radps, m.air_data, r};
    const control::ControllerOutput& out = controller.Step(input, dt_c);
    const Eigen::Vector3d x1_true = x.segment<3>(plant::kMu);
    sigma.Add(x1_true - r.x1d);

    if (options.record_history && k % record_every == 0) {
      HistorySample s;
      s.t_s = t;
      s.x1_true = x1_true;
      s.x1_ref = r.x1d;
      s.x1_measured = m.attitude_rad;
      s.body_rates_radps = x.segment<3>(plant::kP);
      s.command_rad = out.command_rad;
      s.deflection_rad = deflection;
      s.delta1_hat = out.delta1_hat;
      s.delta1_true = truth.TrueDelta1(x, deflection);
      s.delta3_hat = out.delta3_hat;
      s.delta3_true = TrueDelta3(truth, nominal, controller, x, deflection, out.command_rad);
      s.sliding_S = out.sliding_S;
      for (int i = 0; i < 3; ++i) {
        s.fault_gain[i] = actuators.applied_faults()[i].gain;
        s.fault_bias_rad[i] = actuators.applied_faults()[i].bias_rad;
      }
      s.altitude_m = x[plant::kH];
      s.V_mps = x[plant::kV];
      s.mach = air.mach;
      s.dynamic_pressure_Pa = air.dynamic_pressure_Pa;
      result.history.push_back(s);
    }

    if (plant::WingedConeCoefficients(air.mach, x[plant::kAlpha], x[plant::kBeta],
                                      x.segment<3>(plant::kP), x[plant::kV], config.vehicle.span_m,
                                      config.vehicle.chord_m, deflection, config.aero_validity)
            .clamped) {
      ++result.aero_clamped_steps;
    }
    bool left_model = false;
    try {
      for (int j = 0; j < substeps; ++j) {
        const double tj = t + j * h;
        deflection = actuators.Step(out.command_rad, tj, h);
        const auto f = [&truth, &deflection](double, const plant::StateVector& s) {
          return truth.Derivatives(s, deflection);
        };
        x = plant::Rk4Step(f, tj, x, h);
      }
    } catch (const std::domain_error&) {
      // The model refuses states where its equations are singular (|beta| or |gamma| at 90 deg).
      left_model = true;
    }
    reference.Step(t, dt_c);
    result.control_steps = k + 1;
    result.non_finite_replaced = out.non_finite_replaced;
    if (left_model || Diverged(x)) {
      result.diverged = true;
      result.diverged_at_s = t + dt_c;
      break;
    }
  }
  result.sigma_deg = sigma.SigmaDeg();
  result.saturation = actuators.saturation();
  result.simulated_s = result.control_steps * dt_c;
  return result;
}

}  // namespace hgv::bench
