#include "hgv/plant/measurement.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hgv::plant {
namespace {

void RequireStd(double value, const char* name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("MeasurementNoise: NoiseParams::") + name +
                                " must be finite and >= 0, got " + std::to_string(value));
  }
}

}  // namespace

MeasurementNoise::MeasurementNoise(const NoiseParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {
  RequireStd(params.attitude_std_rad, "attitude_std_rad");
  RequireStd(params.rate_std_radps, "rate_std_radps");
  RequireStd(params.dynamic_pressure_std_Pa, "dynamic_pressure_std_Pa");
  RequireStd(params.mach_std, "mach_std");
  RequireStd(params.V_std_mps, "V_std_mps");
  RequireStd(params.gamma_std_rad, "gamma_std_rad");
}

Measurement MeasurementNoise::Measure(const StateVector& x, const AirData& air_data) {
  Measurement m;
  m.attitude_rad = x.segment<3>(kMu);
  m.body_rates_radps = x.segment<3>(kP);
  m.air_data = air_data;
  if (!params_.enabled) return m;

  // Every channel draws every call, so a channel's sequence does not depend on which other
  // channels have a nonzero std.
  for (int i = 0; i < 3; ++i) m.attitude_rad[i] += params_.attitude_std_rad * unit_normal_(rng_);
  for (int i = 0; i < 3; ++i) m.body_rates_radps[i] += params_.rate_std_radps * unit_normal_(rng_);
  m.air_data.dynamic_pressure_Pa += params_.dynamic_pressure_std_Pa * unit_normal_(rng_);
  m.air_data.mach += params_.mach_std * unit_normal_(rng_);
  m.air_data.V_mps += params_.V_std_mps * unit_normal_(rng_);
  m.air_data.gamma_rad += params_.gamma_std_rad * unit_normal_(rng_);
  return m;
}

}  // namespace hgv::plant
