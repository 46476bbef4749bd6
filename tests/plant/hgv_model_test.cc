// The 6-DOF model against a hand computation of eqs. (1)-(3) and the full Euler equations, the
// g1 (9) decomposition of TrueDelta1, and the uncertainty factors.
#include "hgv/plant/hgv_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "hgv/plant/atmosphere.h"
#include "hgv/units.h"
#include "winged_cone_reference.h"

namespace hgv::plant {
namespace hgv_model_test {

StateVector TestState() {
  StateVector x;
  x << 100.0, -50.0, 30000.0, 3000.0, 0.05, 0.3, 0.2, 3.0 * kDegToRad, 0.5 * kDegToRad, 0.1, 0.05,
      -0.08;
  return x;
}

ModelUncertainty Dispersed() {
  ModelUncertainty u;
  u.Cl_factor = 1.2;
  u.Cm_factor = 0.9;
  u.Cn_factor = 1.1;
  u.Ixx_factor = 1.1;
  u.Iyy_factor = 1.2;  // Iyy != Izz: the roll equation's (Iyy - Izz) q r is nonzero
  u.Izz_factor = 0.8;
  u.mass_factor = 0.8;
  return u;
}

// Hand computation, written out from the paper's equations with the reference coefficients.
// The paper's vehicle but with chord != span, so that the pitch equation must use the chord.
VehicleParams ChordNotSpan() {
  VehicleParams v;
  v.chord_m = 0.7;
  return v;
}

StateVector HandDerivatives(const StateVector& s, const Eigen::Vector3d& defl_rad,
                            const ModelUncertainty& u) {
  const double m = 641.7 * u.mass_factor;
  const double Ixx = 65.12 * u.Ixx_factor, Iyy = 247.26 * u.Iyy_factor, Izz = 247.26 * u.Izz_factor;
  const double g = 9.80665, S = 0.5024, b = 0.8, c = 0.7;
  const double V = s[3], gam = s[4], chi = s[5], mu = s[6], al = s[7], be = s[8];
  const double p = s[9], q = s[10], r = s[11];
  const AtmosphereSample atm = StandardAtmosphere1976(s[2]);
  const double Q = 0.5 * atm.density_kgpm3 * V * V;
  const double M = V / atm.speed_of_sound_mps;
  const testing::RefCoefficients k =
      testing::RefWingedCone(M, al / kDegToRad, be, p, q, r, V, b, c, defl_rad[0] / kDegToRad,
                             defl_rad[1] / kDegToRad, defl_rad[2] / kDegToRad);
  const double Cl = k.Cl * u.Cl_factor, Cm = k.Cm * u.Cm_factor, Cn = k.Cn * u.Cn_factor;

  StateVector d;
  d[0] = V * std::cos(gam) * std::cos(chi);
  d[1] = V * std::cos(gam) * std::sin(chi);
  d[2] = V * std::sin(gam);  // H = -z, z' = -V sin(gamma)
  d[3] = -g * std::sin(gam) - Q * S * k.CD / m;
  d[4] = -g / V * std::cos(gam) + Q * S / (m * V) * (k.CL * std::cos(mu) - k.CY * std::sin(mu));
  d[5] = Q * S / (m * V * std::cos(gam)) * (k.CL * std::sin(mu) + k.CY * std::cos(mu));
  d[6] = (p * std::cos(al) + r * std::sin(al)) / std::cos(be) +
         Q * S * k.CL / (m * V) * (std::tan(gam) * std::sin(mu) + std::tan(be)) +
         Q * S * k.CY / (m * V) * std::tan(gam) * std::cos(mu) -
         g / V * std::cos(gam) * std::cos(mu) * std::tan(be);
  d[7] = q - std::tan(be) * (p * std::cos(al) + r * std::sin(al)) +
         (m * g * std::cos(gam) * std::cos(mu) - Q * S * k.CL) / (m * V * std::cos(be));
  d[8] = -r * std::cos(al) + p * std::sin(al) +
         (Q * S * k.CY + m * g * std::cos(gam) * std::sin(mu)) / (m * V);
  d[9] = (Q * S * b * Cl + (Iyy - Izz) * q * r) / Ixx;
  d[10] = (Q * S * c * Cm + (Izz - Ixx) * p * r) / Iyy;
  d[11] = (Q * S * b * Cn + (Ixx - Iyy) * p * q) / Izz;
  return d;
}

// g1 of eq. (9).
Eigen::Matrix3d G1(double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double sec_b = 1.0 / std::cos(beta), tb = std::tan(beta);
  Eigen::Matrix3d g;
  g << sec_b * ca, 0.0, sec_b * sa, -tb * ca, 1.0, -tb * sa, sa, 0.0, -ca;
  return g;
}

TEST(HgvModel, DerivativesMatchHandComputationWithDispersedInertia) {
  const ModelUncertainty u = Dispersed();
  const HgvModel model(ChordNotSpan(), u);
  const StateVector x = TestState();
  const Eigen::Vector3d defl = Eigen::Vector3d(1.0, -3.0, 2.0) * kDegToRad;
  const StateVector lib = model.Derivatives(x, defl);
  const StateVector hand = HandDerivatives(x, defl, u);
  const char* names[] = {"x", "y", "H", "V", "gamma", "chi", "mu", "alpha", "beta", "p", "q", "r"};
  for (int i = 0; i < kStateSize; ++i) {
    EXPECT_NEAR(lib[i], hand[i], 1e-10 * (1.0 + std::abs(hand[i]))) << names[i];
  }
  // Sanity of the kinematics against numbers worked by hand: x' = 3000 cos(0.05) cos(0.3).
  EXPECT_NEAR(lib[kX], 3000.0 * 0.99875026 * 0.95533649, 1e-3);
  EXPECT_NEAR(lib[kH], 3000.0 * 0.04997917, 1e-3);
}

TEST(HgvModel, RollEquationCarriesTheInertiaCrossTerm) {
  // Only Iyy differs between the two models; at nominal Iyy = Izz the cross term vanishes.
  ModelUncertainty u;
  u.Iyy_factor = 1.2;
  const HgvModel dispersed(VehicleParams{}, u);
  const HgvModel nominal(VehicleParams{}, ModelUncertainty{});
  const StateVector x = TestState();
  const Eigen::Vector3d defl = Eigen::Vector3d::Zero();
  const VehicleParams v;
  const double q = x[kQ], r = x[kR];
  const double expected = (1.2 - 1.0) * v.Iyy_kgm2 * q * r / v.Ixx_kgm2;
  EXPECT_NEAR(dispersed.Derivatives(x, defl)[kP] - nominal.Derivatives(x, defl)[kP], expected,
              1e-12);
  EXPECT_NE(expected, 0.0);
}

TEST(HgvModel, TrueDelta1IsAttitudeRateMinusG1TimesBodyRates) {
  const HgvModel model(VehicleParams{}, Dispersed());
  for (double beta_deg : {-8.0, 0.0, 0.5, 10.0}) {
    for (double mu_deg : {-30.0, 0.0, 15.0}) {
      SCOPED_TRACE(::testing::Message() << "beta=" << beta_deg << " mu=" << mu_deg);
      StateVector x = TestState();
      x[kBeta] = beta_deg * kDegToRad;
      x[kMu] = mu_deg * kDegToRad;
      const Eigen::Vector3d defl = Eigen::Vector3d(-1.0, -2.0, 1.5) * kDegToRad;
      const StateVector dx = model.Derivatives(x, defl);
      const Eigen::Vector3d expected =
          dx.segment<3>(kMu) - G1(x[kAlpha], x[kBeta]) * x.segment<3>(kP);
      const Eigen::Vector3d delta1 = model.TrueDelta1(x, defl);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(delta1[i], expected[i], 1e-12) << i;
    }
  }
}

TEST(HgvModel, TrueDelta1BetaHasNoCosBetaFactor) {
  // NOTES.md item 3: eq. (3), not eq. (7), for f_beta. At beta = 10 deg the two differ by 1.5 %.
  const HgvModel model(VehicleParams{}, ModelUncertainty{});
  StateVector x = TestState();
  x[kBeta] = 10.0 * kDegToRad;
  const Eigen::Vector3d defl = Eigen::Vector3d::Zero();
  const AirData air = model.ComputeAirData(x);
  const AeroCoefficients c = model.Coefficients(x, defl);
  const VehicleParams v;
  const double QS = air.dynamic_pressure_Pa * v.ref_area_m2;
  const double mg_term = v.mass_kg * v.gravity_mps2 * std::cos(x[kGamma]) * std::sin(x[kMu]);
  const double eq3 = (QS * c.CY + mg_term) / (v.mass_kg * x[kV]);
  const double eq7 = (QS * c.CY * std::cos(x[kBeta]) + mg_term) / (v.mass_kg * x[kV]);
  const double f_beta = model.TrueDelta1(x, defl)[2];
  EXPECT_NEAR(f_beta, eq3, 1e-12);
  EXPECT_GT(std::abs(f_beta - eq7), 1e3 * 1e-12);
}

TEST(HgvModel, AirDataAtTheInitialCondition) {
  const HgvModel model(VehicleParams{}, ModelUncertainty{});
  StateVector x = StateVector::Zero();
  x[kH] = 30000.0;
  x[kV] = 3000.0;
  x[kGamma] = 0.01;
  const AirData air = model.ComputeAirData(x);
  EXPECT_NEAR(air.dynamic_pressure_Pa, 82.8e3, 0.05e3);  // NOTES.md item 2
  EXPECT_NEAR(air.mach, 9.94, 0.005);
  EXPECT_EQ(air.V_mps, 3000.0);
  EXPECT_EQ(air.gamma_rad, 0.01);
}

TEST(Perturbed, ScalesMassAndInertiasOnly) {
  const VehicleParams n;
  const VehicleParams p = Perturbed(n, Dispersed());
  EXPECT_DOUBLE_EQ(p.mass_kg, 641.7 * 0.8);
  EXPECT_DOUBLE_EQ(p.Ixx_kgm2, 65.12 * 1.1);
  EXPECT_DOUBLE_EQ(p.Iyy_kgm2, 247.26 * 1.2);
  EXPECT_DOUBLE_EQ(p.Izz_kgm2, 247.26 * 0.8);
  EXPECT_EQ(p.span_m, n.span_m);
  EXPECT_EQ(p.chord_m, n.chord_m);
  EXPECT_EQ(p.ref_area_m2, n.ref_area_m2);
  EXPECT_EQ(p.gravity_mps2, n.gravity_mps2);
}

TEST(Perturbed, RejectsNonPositiveFactors) {
  ModelUncertainty u;
  u.Izz_factor = 0.0;
  EXPECT_THROW(Perturbed(VehicleParams{}, u), std::invalid_argument);
  u = ModelUncertainty{};
  u.mass_factor = -1.0;
  EXPECT_THROW(HgvModel(VehicleParams{}, u), std::invalid_argument);
  u = ModelUncertainty{};
  u.Cl_factor = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Perturbed(VehicleParams{}, u), std::invalid_argument);
}

// Each factor scales exactly its own term. p = 0 keeps the pitch/yaw cross terms at zero, and the
// nominal Iyy = Izz keeps the roll one at zero, so the ratios are exact.
TEST(HgvModel, UncertaintyFactorsScaleMomentsAndInertias) {
  StateVector x = TestState();
  x[kP] = 0.0;
  const Eigen::Vector3d defl = Eigen::Vector3d(1.0, -3.0, 2.0) * kDegToRad;
  const HgvModel nominal(VehicleParams{}, ModelUncertainty{});
  const StateVector d0 = nominal.Derivatives(x, defl);
  const auto with = [&](auto setter) {
    ModelUncertainty u;
    setter(u);
    return HgvModel(VehicleParams{}, u).Derivatives(x, defl);
  };
  const StateVector cl = with([](ModelUncertainty& u) { u.Cl_factor = 1.2; });
  const StateVector cm = with([](ModelUncertainty& u) { u.Cm_factor = 0.9; });
  const StateVector cn = with([](ModelUncertainty& u) { u.Cn_factor = 1.1; });
  const StateVector ixx = with([](ModelUncertainty& u) { u.Ixx_factor = 1.25; });
  const StateVector mass = with([](ModelUncertainty& u) { u.mass_factor = 0.8; });
  const double tol = 1e-12;
  EXPECT_NEAR(cl[kP], 1.2 * d0[kP], tol);
  EXPECT_NEAR(cl[kQ], d0[kQ], tol);
  EXPECT_NEAR(cl[kR], d0[kR], tol);
  EXPECT_NEAR(cm[kQ], 0.9 * d0[kQ], tol);
  EXPECT_NEAR(cm[kP], d0[kP], tol);
  EXPECT_NEAR(cn[kR], 1.1 * d0[kR], tol);
  EXPECT_NEAR(cn[kQ], d0[kQ], tol);
  EXPECT_NEAR(ixx[kP], d0[kP] / 1.25, tol);
  // Moment coefficients do not touch the forces; the mass scales the aerodynamic accelerations.
  EXPECT_EQ(cl[kV], d0[kV]);
  const double g_sin = 9.80665 * std::sin(x[kGamma]);
  EXPECT_NEAR(mass[kV] + g_sin, (d0[kV] + g_sin) / 0.8, 1e-12);
  EXPECT_EQ(mass[kP], d0[kP]);
  EXPECT_NE(d0[kP], 0.0);
  EXPECT_NE(d0[kQ], 0.0);
  EXPECT_NE(d0[kR], 0.0);
}

TEST(HgvModel, CoefficientsReportClamping) {
  const HgvModel model(VehicleParams{}, ModelUncertainty{});
  StateVector x = TestState();
  EXPECT_FALSE(model.Coefficients(x, Eigen::Vector3d::Zero()).clamped);
  EXPECT_TRUE(model.Coefficients(x, Eigen::Vector3d(0.0, 25.0 * kDegToRad, 0.0)).clamped);
  x[kV] = 9000.0;  // Mach 29.8 at 30 km
  EXPECT_TRUE(model.Coefficients(x, Eigen::Vector3d::Zero()).clamped);
}

TEST(HgvModel, FiniteOverReasonableStates) {
  const HgvModel model(VehicleParams{}, Dispersed());
  for (double H : {0.0, 20e3, 45e3, 90e3}) {
    for (double V : {300.0, 3000.0, 7000.0}) {
      for (double alpha_deg : {-10.0, 2.0, 25.0}) {
        for (double beta_deg : {-15.0, 0.0, 15.0}) {
          for (double mu_deg : {-80.0, 0.0, 60.0}) {
            StateVector x = TestState();
            x[kH] = H;
            x[kV] = V;
            x[kAlpha] = alpha_deg * kDegToRad;
            x[kBeta] = beta_deg * kDegToRad;
            x[kMu] = mu_deg * kDegToRad;
            x[kGamma] = -0.3;
            const StateVector d = model.Derivatives(x, Eigen::Vector3d(0.4, -0.4, 0.4));
            ASSERT_TRUE(d.allFinite()) << H << " " << V << " " << alpha_deg << " " << beta_deg;
            ASSERT_TRUE(model.TrueDelta1(x, Eigen::Vector3d::Zero()).allFinite());
          }
        }
      }
    }
  }
}

TEST(HgvModel, RejectsUnphysicalStates) {
  const HgvModel model(VehicleParams{}, ModelUncertainty{});
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  StateVector x = TestState();
  x[kV] = 0.0;
  EXPECT_THROW(model.Derivatives(x, zero), std::domain_error);
  x = TestState();
  x[kAlpha] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(model.Derivatives(x, zero), std::domain_error);
  x = TestState();
  x[kBeta] = kPi / 2;
  EXPECT_THROW(model.Derivatives(x, zero), std::domain_error);
  x = TestState();
  EXPECT_THROW(model.Derivatives(x, Eigen::Vector3d(0.0, std::nan(""), 0.0)), std::domain_error);
  try {
    x = TestState();
    x[kQ] = std::numeric_limits<double>::infinity();
    model.Derivatives(x, zero);
    FAIL() << "no throw";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("q_radps"), std::string::npos) << e.what();
  }
}

TEST(HgvModel, RejectsBadVehicleParams) {
  VehicleParams v;
  v.ref_area_m2 = 0.0;
  EXPECT_THROW(HgvModel(v, ModelUncertainty{}), std::invalid_argument);
  AeroValidity bad;
  bad.mach_min = 30.0;
  EXPECT_THROW(HgvModel(VehicleParams{}, ModelUncertainty{}, bad), std::invalid_argument);
}

}  // namespace hgv_model_test
}  // namespace hgv::plant
