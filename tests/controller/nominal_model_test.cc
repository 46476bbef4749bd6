// The controller's nominal model: g1 (9), dg1/dt, g2 (13), f2 (11), against hand values, the
// scalar kinematics of eq. (3) and the NOTES.md check values.
#include "hgv/controller/nominal_model.h"

#include <cmath>

#include <Eigen/LU>

#include <gtest/gtest.h>

#include "hgv/controller/ftc_controller.h"
#include "hgv/plant/aerodynamics.h"
#include "hgv/plant/hgv_model.h"
#include "hgv/plant/state.h"
#include "hgv/units.h"

namespace hgv::control {
namespace nominal_model_test {

void ExpectMatrixNear(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected, double tol) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(actual(i, j), expected(i, j), tol) << "entry (" << i << ", " << j << ")";
}

TEST(NominalModelG1, HandValuesAtAlpha30Beta0) {
  // cos 30 = sqrt(3)/2, sin 30 = 1/2, sec 0 = 1, tan 0 = 0.
  Eigen::Matrix3d expected;
  expected << 0.8660254037844386, 0, 0.5,  //
      0, 1, 0,                             //
      0.5, 0, -0.8660254037844386;
  ExpectMatrixNear(FtcController::G1(30 * kDegToRad, 0.0), expected, 1e-15);
}

TEST(NominalModelG1, HandValuesAtAlpha60Beta45) {
  // cos 60 = 1/2, sin 60 = sqrt(3)/2, sec 45 = sqrt(2), tan 45 = 1.
  Eigen::Matrix3d expected;
  expected << 0.7071067811865476, 0, 1.2247448713915890,  //
      -0.5, 1, -0.8660254037844386,                       //
      0.8660254037844386, 0, -0.5;
  ExpectMatrixNear(FtcController::G1(60 * kDegToRad, 45 * kDegToRad), expected, 1e-14);
}

TEST(NominalModelG1, TimesRatesIsTheKinematicPartOfEq3) {
  const double alpha = 0.13, beta = -0.04;
  const Eigen::Vector3d x2(0.2, -0.05, 0.11);
  const double p = x2[0], q = x2[1], r = x2[2];
  // First terms of eq. (3), written out as the paper prints them.
  const double mu_dot = (p * std::cos(alpha) + r * std::sin(alpha)) / std::cos(beta);
  const double alpha_dot = q - std::tan(beta) * (p * std::cos(alpha) + r * std::sin(alpha));
  const double beta_dot = -r * std::cos(alpha) + p * std::sin(alpha);
  const Eigen::Vector3d rates = FtcController::G1(alpha, beta) * x2;
  EXPECT_NEAR(rates[0], mu_dot, 1e-15);
  EXPECT_NEAR(rates[1], alpha_dot, 1e-15);
  EXPECT_NEAR(rates[2], beta_dot, 1e-15);
}

TEST(NominalModelG1, DeterminantIsMinusSecBeta) {
  // Expanding along the middle column: det g1 = -(sec b cos^2 a + sec b sin^2 a) = -sec b, so b of
  // (18) is invertible whenever g2 is.
  EXPECT_NEAR(FtcController::G1(0.3, 0.2).determinant(), -1.0 / std::cos(0.2), 1e-14);
}

TEST(NominalModelG1Dot, MatchesCentralDifferenceAlongATrajectory) {
  // alpha(t) = 0.1 + 0.3 t, beta(t) = 0.05 - 0.2 t at t = 0.
  const double h = 1e-6;
  const Eigen::Matrix3d numeric = (NominalModel::G1(0.1 + 0.3 * h, 0.05 - 0.2 * h) -
                                   NominalModel::G1(0.1 - 0.3 * h, 0.05 + 0.2 * h)) /
                                  (2 * h);
  ExpectMatrixNear(NominalModel::G1Dot(0.1, 0.05, 0.3, -0.2), numeric, 1e-8);
}

class NominalModelAero : public ::testing::Test {
 protected:
  plant::VehicleParams vehicle;  // the paper's vehicle
  NominalModel model{vehicle, plant::AeroValidity{}};
  // The glide condition of NOTES.md item 2.
  plant::AirData air{82.8e3, 9.94, 3000.0, 0.0};
  double alpha = 2 * kDegToRad;
};

TEST_F(NominalModelAero, G2MatchesEq13AndTheNotesValues) {
  const Eigen::Matrix3d g2 = model.G2(air, alpha);
  const plant::ControlDerivatives cd = plant::WingedConeControlDerivatives(9.94, alpha);
  const double qs = 82.8e3 * 0.5024;
  EXPECT_NEAR(g2(0, 0), qs * 0.8 * cd.Cl_da_per_rad / 65.12, 1e-12);
  EXPECT_NEAR(g2(1, 1), qs * 0.8 * cd.Cm_de_per_rad / 247.26, 1e-12);
  EXPECT_NEAR(g2(2, 2), qs * 0.8 * cd.Cn_dr_per_rad / 247.26, 1e-12);
  // NOTES.md: g2 = diag(6.9, 3.7, -2.6) 1/s^2 per rad for the paper's vehicle at this condition.
  EXPECT_NEAR(g2(0, 0), 6.9, 0.03 * 6.9);
  EXPECT_NEAR(g2(1, 1), 3.7, 0.03 * 3.7);
  EXPECT_NEAR(g2(2, 2), -2.6, 0.03 * 2.6);
  EXPECT_EQ(g2(0, 1), 0.0);
  EXPECT_EQ(g2(1, 2), 0.0);
  EXPECT_EQ(g2(2, 0), 0.0);
  // Eq. (13) is linear in the dynamic pressure.
  plant::AirData half = air;
  half.dynamic_pressure_Pa *= 0.5;
  EXPECT_NEAR(model.G2(half, alpha)(1, 1), 0.5 * g2(1, 1), 1e-12);
}

TEST_F(NominalModelAero, F2AtRestIsThePitchMomentAtZeroDeflection) {
  // beta = p = q = r = 0 leaves f_q = Q S c (Cma + 2 Cm_e(0)) / Iyy (NOTES.md item 15). By hand at
  // M 9.94, alpha 2 deg: Cm_e(0) = -5.67e-5 - 6.59e-5 (2) - 1.51e-6 (9.94) - 4.46e-6 (2)(9.94)
  // = -2.921742e-4, so 2 Cm_e(0) = -5.843484e-4, 25 % of Cma = +0.00230966 (NOTES.md check value).
  const double cm = 0.00230966 - 5.843484e-4;
  const Eigen::Vector3d f2 =
      model.F2(Eigen::Vector3d(0.0, alpha, 0.0), Eigen::Vector3d::Zero(), air);
  EXPECT_EQ(f2[0], 0.0);
  EXPECT_EQ(f2[2], 0.0);
  EXPECT_NEAR(f2[1], 82.8e3 * 0.5024 * 0.8 * cm / 247.26, 1e-5 * 0.24);
}

TEST_F(NominalModelAero, F2AtRestIsThePlantsPitchAccelerationAtZeroDeflection) {
  // A second computation: the plant's own q_dot for the nominal vehicle with every surface at 0.
  const plant::HgvModel plant_model(vehicle, plant::ModelUncertainty{});
  plant::StateVector x = plant::StateVector::Zero();
  x[plant::kH] = 30000.0;
  x[plant::kV] = 3000.0;
  for (double alpha_deg : {2.0, 4.0, 6.0}) {
    x[plant::kAlpha] = alpha_deg * kDegToRad;
    const plant::AirData a = plant_model.ComputeAirData(x);
    const double q_dot = plant_model.Derivatives(x, Eigen::Vector3d::Zero())[plant::kQ];
    const Eigen::Vector3d f2 = model.F2(x.segment<3>(plant::kMu), Eigen::Vector3d::Zero(), a);
    EXPECT_NEAR(f2[1], q_dot, 1e-14) << alpha_deg;
  }
}

TEST_F(NominalModelAero, F2WithSideslipAndRatesMatchesEq11) {
  const double beta = 0.01, p = 0.05, q = 0.1, r = -0.08, V = 3000.0, b = 0.8, c = 0.8;
  // NOTES.md polynomials evaluated at M = 9.94, alpha = 2 deg (separately, by hand/calculator);
  // Cma, Cmq, Cnb, Cnr agree with the check values 0.00231, -0.246, -0.028, -0.495.
  const double Clb = -0.0237525, Clp = -0.0493124, Cma = 0.00230966, Cmq = -0.245757,
               Cnb = -0.0277890, Cnr = -0.494641;
  const double qsb = 82.8e3 * 0.5024 * b;
  const double fp = qsb * (Clb * beta + Clp * p * b / (2 * V)) / 65.12;
  // Iyy = Izz: no gyroscopic roll term, but (Izz - Ixx) p r and (Ixx - Iyy) p q remain.
  const double Cm0 =
      -5.843484e-4;  // 2 Cm_e(0), by hand in F2AtRestIsThePitchMomentAtZeroDeflection
  const double fq = (qsb * (Cm0 + Cma + Cmq * q * c / (2 * V)) + (247.26 - 65.12) * p * r) / 247.26;
  const double fr =
      (qsb * (Cnb * beta + Cnr * r * b / (2 * V)) + (65.12 - 247.26) * p * q) / 247.26;
  const Eigen::Vector3d f2 =
      model.F2(Eigen::Vector3d(0.3, alpha, beta), Eigen::Vector3d(p, q, r), air);
  EXPECT_NEAR(f2[0], fp, 1e-5 * std::abs(fp));
  EXPECT_NEAR(f2[1], fq, 1e-5 * std::abs(fq));
  EXPECT_NEAR(f2[2], fr, 1e-5 * std::abs(fr));
}

TEST(NominalModelF2, FullEulerInertiaTermsWithUnequalInertia) {
  // Q = 0 leaves only the gyroscopic terms; Iyy != Izz exercises the roll term the paper drops.
  plant::VehicleParams v;
  v.Ixx_kgm2 = 65.12;
  v.Iyy_kgm2 = 300.0;
  v.Izz_kgm2 = 247.26;
  const NominalModel model(v, plant::AeroValidity{});
  const plant::AirData still{0.0, 9.94, 3000.0, 0.0};
  const Eigen::Vector3d f2 =
      model.F2(Eigen::Vector3d(0.0, 0.03, 0.0), Eigen::Vector3d(0.1, 0.2, 0.3), still);
  EXPECT_NEAR(f2[0], (300.0 - 247.26) * 0.2 * 0.3 / 65.12, 1e-15);  // 0.0485934
  EXPECT_NEAR(f2[1], (247.26 - 65.12) * 0.1 * 0.3 / 300.0, 1e-15);  // 0.0182140
  EXPECT_NEAR(f2[2], (65.12 - 300.0) * 0.1 * 0.2 / 247.26, 1e-15);  // -0.0189986
}

}  // namespace nominal_model_test
}  // namespace hgv::control
