#pragma once
// What the vehicle's sensors report: FADS (mu, alpha, beta, air data) and INS (p, q, r), with
// seeded white noise per channel (NOTES.md item 11: std 0.1 deg and 0.1 deg/s by default).

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "hgv/plant/hgv_model.h"
#include "hgv/plant/ziggurat_normal.h"
#include "hgv/units.h"

namespace hgv::plant {

struct Measurement {
  Eigen::Vector3d attitude_rad = Eigen::Vector3d::Zero();      // [mu, alpha, beta]
  Eigen::Vector3d body_rates_radps = Eigen::Vector3d::Zero();  // [p, q, r]
  AirData air_data{};
};

struct NoiseParams {
  double attitude_std_rad = 0.1 * kDegToRad;
  double rate_std_radps = 0.1 * kDegToRad;
  double dynamic_pressure_std_Pa = 0.0;
  double mach_std = 0.0;
  double V_std_mps = 0.0;
  double gamma_std_rad = 0.0;
  bool enabled = true;
};

// Seeded noise source. Its generator is the only state; identical seeds give identical sequences.
class MeasurementNoise {
 public:
  MeasurementNoise(const NoiseParams& params, std::uint64_t seed);
  // True values in, noisy measurement out.
  Measurement Measure(const StateVector& x, const AirData& air_data);

 private:
  NoiseParams params_;
  std::mt19937_64 rng_;
  ZigguratNormal unit_normal_;
};

}  // namespace hgv::plant
