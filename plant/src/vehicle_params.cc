#include "hgv/plant/vehicle_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hgv::plant {
namespace {

// A scale factor of a mass or an inertia must keep it positive, or the dynamics divide by zero.
void RequirePositiveFactor(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("Perturbed: ModelUncertainty::") + name +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

void RequireFiniteFactor(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("Perturbed: ModelUncertainty::") + name +
                                " must be finite, got " + std::to_string(value));
  }
}

}  // namespace

VehicleParams Perturbed(const VehicleParams& nominal, const ModelUncertainty& uncertainty) {
  RequireFiniteFactor(uncertainty.Cl_factor, "Cl_factor");
  RequireFiniteFactor(uncertainty.Cm_factor, "Cm_factor");
  RequireFiniteFactor(uncertainty.Cn_factor, "Cn_factor");
  RequirePositiveFactor(uncertainty.Ixx_factor, "Ixx_factor");
  RequirePositiveFactor(uncertainty.Iyy_factor, "Iyy_factor");
  RequirePositiveFactor(uncertainty.Izz_factor, "Izz_factor");
  RequirePositiveFactor(uncertainty.mass_factor, "mass_factor");

  VehicleParams perturbed = nominal;
  perturbed.mass_kg *= uncertainty.mass_factor;
  perturbed.Ixx_kgm2 *= uncertainty.Ixx_factor;
  perturbed.Iyy_kgm2 *= uncertainty.Iyy_factor;
  perturbed.Izz_kgm2 *= uncertainty.Izz_factor;
  return perturbed;
}

}  // namespace hgv::plant
