#include "hgv/plant/atmosphere.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hgv::plant {
namespace {

// Constants of the 1976 standard. R* / M0 (= 287.0531) and the separately stated R = 287.053
// differ in the 7th digit; the standard uses R* and M0 for the hydrostatics and density.
constexpr double kRStar = 8.31432;  // J/(mol K)
constexpr double kM0 = 0.0289644;   // kg/mol
constexpr double kG0 = 9.80665;     // m/s^2
constexpr double kRAir = 287.053;   // J/(kg K), speed of sound only
constexpr double kGammaAir = 1.4;
constexpr double kEarthRadius = 6356766;  // m, r0 of the geopotential conversion
constexpr double kMinAltitude_m = -5000.0;
constexpr double kMaxAltitude_m = 86000.0;

struct Layer {
  double H_b_m;    // geopotential base height
  double L_b_Kpm;  // temperature gradient
  double T_b_K;
  double P_b_Pa;
};

// NOTES.md "Atmosphere and gravity" (base pressures as the standard tabulates them).
constexpr std::array<Layer, 7> kLayers{{
    {0.0, -0.0065, 288.15, 101325.0},
    {11000.0, 0.0, 216.65, 22632.06},
    {20000.0, 0.001, 216.65, 5474.889},
    {32000.0, 0.0028, 228.65, 868.0187},
    {47000.0, 0.0, 270.65, 110.9063},
    {51000.0, -0.0028, 270.65, 66.93887},
    {71000.0, -0.002, 214.65, 3.956420},
}};

}  // namespace

AtmosphereSample StandardAtmosphere1976(double geometric_altitude_m) {
  if (!std::isfinite(geometric_altitude_m)) {
    throw std::invalid_argument("StandardAtmosphere1976: geometric_altitude_m is not finite (" +
                                std::to_string(geometric_altitude_m) + ")");
  }
  const double z = std::clamp(geometric_altitude_m, kMinAltitude_m, kMaxAltitude_m);
  const double H = z * kEarthRadius / (z + kEarthRadius);

  // Below 0 m the first layer is extrapolated, as the standard does down to -5 km.
  std::size_t b = 0;
  while (b + 1 < kLayers.size() && H >= kLayers[b + 1].H_b_m) ++b;
  const Layer& layer = kLayers[b];

  const double dH = H - layer.H_b_m;
  const double g0M0_over_R = kG0 * kM0 / kRStar;
  AtmosphereSample s{};
  if (layer.L_b_Kpm == 0.0) {
    s.temperature_K = layer.T_b_K;
    s.pressure_Pa = layer.P_b_Pa * std::exp(-g0M0_over_R * dH / layer.T_b_K);
  } else {
    s.temperature_K = layer.T_b_K + layer.L_b_Kpm * dH;
    s.pressure_Pa =
        layer.P_b_Pa * std::pow(layer.T_b_K / s.temperature_K, g0M0_over_R / layer.L_b_Kpm);
  }
  s.density_kgpm3 = s.pressure_Pa * kM0 / (kRStar * s.temperature_K);
  s.speed_of_sound_mps = std::sqrt(kGammaAir * kRAir * s.temperature_K);
  return s;
}

}  // namespace hgv::plant
