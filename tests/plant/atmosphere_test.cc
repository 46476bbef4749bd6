// US Standard Atmosphere 1976 against the standard's own tables (geometric altitude).
#include "hgv/plant/atmosphere.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hgv::plant {
namespace atmosphere_test {

struct TableRow {
  double z_m, T_K, P_Pa, rho_kgpm3, a_mps;  // a < 0: not checked at that row
};

// U.S. Standard Atmosphere 1976, tables by geometric altitude (T to 3 decimals, P and rho to
// 5 significant digits, a to 2 decimals). One row per layer of the model, plus the surface.
const TableRow kTable[] = {
    {-2000.0, 301.154, 1.2778e5, 1.4782, 347.89},
    {0.0, 288.150, 1.01325e5, 1.2250, 340.29},
    {11000.0, 216.774, 2.2699e4, 3.6480e-1, 295.15},
    {20000.0, 216.650, 5.5293e3, 8.8910e-2, 295.07},
    {30000.0, 226.509, 1.1970e3, 1.8410e-2, 301.71},
    {40000.0, 250.350, 2.8714e2, 3.9957e-3, 317.19},
    {50000.0, 270.650, 7.9779e1, 1.0269e-3, 329.80},
    {60000.0, 247.021, 2.1958e1, 3.0968e-4, 315.07},
    {70000.0, 219.585, 5.2209e0, 8.2829e-5, -1.0},
    {80000.0, 198.639, 1.0524e0, 1.8458e-5, 282.54},
};

TEST(StandardAtmosphere1976, MatchesTheStandardsTables) {
  for (const TableRow& row : kTable) {
    SCOPED_TRACE(row.z_m);
    const AtmosphereSample s = StandardAtmosphere1976(row.z_m);
    EXPECT_NEAR(s.temperature_K, row.T_K, 0.002);
    // Table precision is 5 significant digits; 1e-4 relative covers its rounding.
    EXPECT_NEAR(s.pressure_Pa / row.P_Pa, 1.0, 1e-4);
    EXPECT_NEAR(s.density_kgpm3 / row.rho_kgpm3, 1.0, 1e-4);
    if (row.a_mps > 0.0) {
      EXPECT_NEAR(s.speed_of_sound_mps, row.a_mps, 0.006);
    }
  }
}

TEST(StandardAtmosphere1976, NotesCheckValuesAt30km) {
  const AtmosphereSample s = StandardAtmosphere1976(30000.0);
  EXPECT_NEAR(s.temperature_K, 226.51, 0.005);
  EXPECT_NEAR(s.density_kgpm3, 1.8410e-2, 0.00005e-2);
  EXPECT_NEAR(s.speed_of_sound_mps, 301.71, 0.005);
}

TEST(StandardAtmosphere1976, ContinuousAcrossLayerBoundaries) {
  // Geometric altitudes of the geopotential bases 11, 20, 32, 47, 51, 71 km.
  const double r0 = 6356766.0;
  for (double H : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    SCOPED_TRACE(H);
    const double z = H * r0 / (r0 - H);
    const AtmosphereSample below = StandardAtmosphere1976(z - 1e-3);
    const AtmosphereSample above = StandardAtmosphere1976(z + 1e-3);
    EXPECT_NEAR(below.temperature_K, above.temperature_K, 1e-4);
    EXPECT_NEAR(below.pressure_Pa / above.pressure_Pa, 1.0, 1e-6);
  }
}

TEST(StandardAtmosphere1976, ClampsOutsideItsRange) {
  const AtmosphereSample top = StandardAtmosphere1976(86000.0);
  const AtmosphereSample above = StandardAtmosphere1976(120000.0);
  EXPECT_EQ(top.pressure_Pa, above.pressure_Pa);
  EXPECT_EQ(top.temperature_K, above.temperature_K);
  EXPECT_EQ(StandardAtmosphere1976(-5000.0).density_kgpm3,
            StandardAtmosphere1976(-9000.0).density_kgpm3);
  // Table value at 86 km: molecular-scale temperature 186.946 K.
  EXPECT_NEAR(top.temperature_K, 186.946, 0.002);
}

TEST(StandardAtmosphere1976, RejectsNonFiniteAltitude) {
  EXPECT_THROW(StandardAtmosphere1976(std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

}  // namespace atmosphere_test
}  // namespace hgv::plant
