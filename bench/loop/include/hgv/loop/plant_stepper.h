#pragma once
// The plant side of one control step, as the model-in-the-loop runner and the plant participant
// both run it:
//   m_k = x_k measured (plant/measurement.h: true values plus seeded noise)
//   for each substep j of the step (h = plant_step_s):  d = positions(t_j) ; x = RK4(x, d held)
// RK4 on the perturbed truth model's derivatives (eqs. (1)-(4), plant/hgv_model.h). The step ends
// the run when the state leaves the model's envelope or the model refuses it (domain_error).

#include <cstdint>
#include <stdexcept>

#include <Eigen/Core>

#include "hgv/plant/aerodynamics.h"
#include "hgv/plant/hgv_model.h"
#include "hgv/plant/measurement.h"
#include "hgv/plant/rk4.h"
#include "hgv/plant/state.h"
#include "hgv/plant/vehicle_params.h"

namespace hgv::loop {

// Outside this envelope the model (and the aero fits) mean nothing: the run is stopped and marked
// diverged. Non-finite, |alpha| or |beta| > 90 deg, |mu| > 180 deg, H < 0 or V < 100 m/s.
bool Diverged(const plant::StateVector& x);
// The first limit x breaks, as text for the report ("|alpha| > 90 deg"), or nullptr if inside.
// Static strings: the loop may call it without allocating.
const char* EnvelopeViolation(const plant::StateVector& x);

// Parameters of the plant side (value type; the state x is the caller's).
struct PlantParams {
  plant::VehicleParams vehicle;         // nominal: its geometry is what the aero-fit check uses
  plant::ModelUncertainty uncertainty;  // what the plant flies
  plant::AeroValidity aero_validity;
  plant::NoiseParams noise;
  std::uint64_t noise_seed = 1;
  double plant_step_s = 0.001;
  double control_period_s = 0.001;  // a whole multiple of plant_step_s
};

class PlantStepper {
 public:
  explicit PlantStepper(const PlantParams& params);

  const plant::HgvModel& truth() const { return truth_; }
  plant::AirData AirData(const plant::StateVector& x) const { return truth_.ComputeAirData(x); }
  // m_k from x_k and its air data; advances the noise sequence.
  plant::Measurement Measure(const plant::StateVector& x, const plant::AirData& air) {
    return noise_.Measure(x, air);
  }
  // Whether the aero fits clamp an input at x_k with the positions acting now.
  bool AeroClamped(const plant::StateVector& x, const plant::AirData& air,
                   const Eigen::Vector3d& deflection_rad) const;

  // x_k -> x_{k+1} over the control step starting at t_s: positions_at(t_j, h) gives the
  // deflections acting over substep j (kept in deflection_rad). Returns false when the run must
  // stop: the model refused a state (x is then the last state it accepted) or x left the envelope.
  template <typename PositionsAt>
  bool Advance(double t_s, const PositionsAt& positions_at, plant::StateVector& x,
               Eigen::Vector3d& deflection_rad) const {
    const double h = params_.plant_step_s;
    try {
      for (int j = 0; j < substeps_; ++j) {
        const double tj = t_s + j * h;
        deflection_rad = positions_at(tj, h);
        const auto f = [this, &deflection_rad](double, const plant::StateVector& s) {
          return truth_.Derivatives(s, deflection_rad);
        };
        x = plant::Rk4Step(f, tj, x, h);
      }
    } catch (const std::domain_error&) {
      // The model refuses states where its equations are singular (|beta| or |gamma| at 90 deg).
      return false;
    }
    return !Diverged(x);
  }
  // The same with deflection_rad held over the whole step (the positions the bridge fed back).
  bool AdvanceHeld(double t_s, plant::StateVector& x, Eigen::Vector3d& deflection_rad) const {
    const Eigen::Vector3d held = deflection_rad;
    return Advance(
        t_s, [&held](double, double) { return held; }, x, deflection_rad);
  }

  const PlantParams& params() const { return params_; }

 private:
  PlantParams params_;
  plant::HgvModel truth_;
  plant::MeasurementNoise noise_;
  int substeps_;
};

}  // namespace hgv::loop
