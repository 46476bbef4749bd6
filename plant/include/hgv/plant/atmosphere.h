#pragma once
// US Standard Atmosphere 1976 below 86 km (geopotential layers, NOTES.md "Atmosphere and gravity").

namespace hgv::plant {

struct AtmosphereSample {
  double temperature_K;
  double pressure_Pa;
  double density_kgpm3;
  double speed_of_sound_mps;
};

// geometric_altitude_m is converted to geopotential height H = z r0 / (z + r0), r0 = 6356766 m.
// Altitudes outside [-5 km, 86 km] are clamped to that range (the model's validity).
AtmosphereSample StandardAtmosphere1976(double geometric_altitude_m);

}  // namespace hgv::plant
