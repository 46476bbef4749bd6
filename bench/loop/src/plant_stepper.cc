#include "hgv/loop/plant_stepper.h"

#include <cmath>

#include "hgv/units.h"

namespace hgv::loop {

const char* EnvelopeViolation(const plant::StateVector& x) {
  if (!x.allFinite()) return "a state is not finite";
  if (std::abs(x[plant::kAlpha]) > 0.5 * kPi) return "|alpha| > 90 deg";
  if (std::abs(x[plant::kBeta]) > 0.5 * kPi) return "|beta| > 90 deg";
  if (std::abs(x[plant::kMu]) > kPi) return "|mu| > 180 deg";
  if (x[plant::kH] < 0.0) return "altitude < 0 m";
  if (x[plant::kV] < plant::kEnvelopeMinSpeed_mps) return "V < 100 m/s";
  return nullptr;
}

bool Diverged(const plant::StateVector& x) {
  return EnvelopeViolation(x) != nullptr;
}

PlantStepper::PlantStepper(const PlantParams& params)
    : params_(params),
      truth_(params.vehicle, params.uncertainty, params.aero_validity),
      noise_(params.noise, params.noise_seed),
      substeps_(static_cast<int>(std::lround(params.control_period_s / params.plant_step_s))) {}

bool PlantStepper::AeroClamped(const plant::StateVector& x, const plant::AirData& air,
                               const Eigen::Vector3d& deflection_rad) const {
  return plant::WingedConeInputsClamped(air.mach, x[plant::kAlpha], deflection_rad,
                                        params_.aero_validity);
}

}  // namespace hgv::loop
