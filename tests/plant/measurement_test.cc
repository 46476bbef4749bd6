// Seeded measurement noise: reproducible by seed, configured std per channel, off when disabled.
#include "hgv/plant/measurement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "hgv/units.h"
namespace hgv::plant {
namespace measurement_test {

StateVector SomeState() {
  StateVector x = StateVector::Zero();
  x[kH] = 30000.0;
  x[kV] = 3000.0;
  x[kMu] = 0.1;
  x[kAlpha] = 0.035;
  x[kBeta] = -0.01;
  x[kP] = 0.02;
  x[kQ] = -0.03;
  x[kR] = 0.04;
  return x;
}

const AirData kAir{82.8e3, 9.94, 3000.0, 0.0};

TEST(MeasurementNoise, DisabledReturnsTrueValues) {
  NoiseParams p;
  p.enabled = false;
  p.dynamic_pressure_std_Pa = 100.0;
  MeasurementNoise noise(p, 7);
  const StateVector x = SomeState();
  const Measurement m = noise.Measure(x, kAir);
  EXPECT_EQ(m.attitude_rad, x.segment<3>(kMu));
  EXPECT_EQ(m.body_rates_radps, x.segment<3>(kP));
  EXPECT_EQ(m.air_data.dynamic_pressure_Pa, kAir.dynamic_pressure_Pa);
  EXPECT_EQ(m.air_data.mach, kAir.mach);
  EXPECT_EQ(m.air_data.V_mps, kAir.V_mps);
  EXPECT_EQ(m.air_data.gamma_rad, kAir.gamma_rad);
}

TEST(MeasurementNoise, SameSeedSameSequenceOtherSeedOther) {
  const NoiseParams p;
  MeasurementNoise a(p, 42), b(p, 42), c(p, 43);
  const StateVector x = SomeState();
  bool any_differs = false;
  for (int i = 0; i < 1000; ++i) {
    const Measurement ma = a.Measure(x, kAir), mb = b.Measure(x, kAir), mc = c.Measure(x, kAir);
    ASSERT_EQ(ma.attitude_rad, mb.attitude_rad);
    ASSERT_EQ(ma.body_rates_radps, mb.body_rates_radps);
    if (ma.attitude_rad != mc.attitude_rad) any_differs = true;
  }
  EXPECT_TRUE(any_differs);
}

// Sample mean and std of each channel over 1e5 draws. The std estimate's own spread is
// std/sqrt(2n) = 0.2 %, so 3 % is a loose but failing-when-wrong bound.
TEST(MeasurementNoise, ChannelsHaveTheConfiguredStd) {
  NoiseParams p;  // defaults: 0.1 deg, 0.1 deg/s (NOTES.md item 11)
  p.dynamic_pressure_std_Pa = 250.0;
  p.mach_std = 0.02;
  p.V_std_mps = 1.5;
  p.gamma_std_rad = 0.001;
  MeasurementNoise noise(p, 2024);
  const StateVector x = SomeState();
  constexpr int kN = 100000;
  constexpr int kChannels = 10;
  std::vector<double> sum(kChannels, 0.0), sum2(kChannels, 0.0);
  for (int i = 0; i < kN; ++i) {
    const Measurement m = noise.Measure(x, kAir);
    const double e[kChannels] = {m.attitude_rad[0] - x[kMu],
                                 m.attitude_rad[1] - x[kAlpha],
                                 m.attitude_rad[2] - x[kBeta],
                                 m.body_rates_radps[0] - x[kP],
                                 m.body_rates_radps[1] - x[kQ],
                                 m.body_rates_radps[2] - x[kR],
                                 m.air_data.dynamic_pressure_Pa - kAir.dynamic_pressure_Pa,
                                 m.air_data.mach - kAir.mach,
                                 m.air_data.V_mps - kAir.V_mps,
                                 m.air_data.gamma_rad - kAir.gamma_rad};
    for (int k = 0; k < kChannels; ++k) {
      sum[k] += e[k];
      sum2[k] += e[k] * e[k];
    }
  }
  const double expected[kChannels] = {0.1 * kDegToRad,
                                      0.1 * kDegToRad,
                                      0.1 * kDegToRad,
                                      0.1 * kDegToRad,
                                      0.1 * kDegToRad,
                                      0.1 * kDegToRad,
                                      250.0,
                                      0.02,
                                      1.5,
                                      0.001};
  for (int k = 0; k < kChannels; ++k) {
    const double mean = sum[k] / kN;
    const double sd = std::sqrt(sum2[k] / kN - mean * mean);
    EXPECT_NEAR(sd / expected[k], 1.0, 0.03) << "channel " << k;
    EXPECT_LT(std::abs(mean), 5.0 * expected[k] / std::sqrt(double(kN))) << "channel " << k;
  }
}

TEST(MeasurementNoise, ZeroStdChannelIsExact) {
  const NoiseParams p;  // air-data std defaults to zero
  MeasurementNoise noise(p, 1);
  const Measurement m = noise.Measure(SomeState(), kAir);
  EXPECT_EQ(m.air_data.dynamic_pressure_Pa, kAir.dynamic_pressure_Pa);
  EXPECT_EQ(m.air_data.mach, kAir.mach);
  EXPECT_NE(m.attitude_rad[1], SomeState()[kAlpha]);
}

TEST(MeasurementNoise, RejectsNegativeStd) {
  NoiseParams p;
  p.rate_std_radps = -0.1;
  EXPECT_THROW(MeasurementNoise(p, 1), std::invalid_argument);
}

}  // namespace measurement_test
}  // namespace hgv::plant
