// Winged-cone fits against the NOTES.md check values, a second (monomial-table) implementation of
// the fits, finite differences for the control derivatives, and the g2 (13) of the paper's vehicle.
#include "hgv/plant/aerodynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "hgv/plant/atmosphere.h"
#include "hgv/plant/vehicle_params.h"
#include "hgv/units.h"
#include "winged_cone_reference.h"

namespace hgv::plant {
namespace aerodynamics_test {

// NOTES.md check values at M = 9.94, alpha = 2 deg; tolerance half a unit of the last printed
// digit.
TEST(WingedConeTerms, NotesCheckValues) {
  const AeroTerms t = WingedConeTerms(9.94, 2.0);
  EXPECT_NEAR(t.CLa, 0.0188, 0.00005);
  EXPECT_NEAR(t.Cma, 0.00231, 0.000005);
  EXPECT_GT(t.Cma, 0.0);  // pitch-unstable
  EXPECT_NEAR(t.CYb, -0.42, 0.005);
  EXPECT_NEAR(t.Cnb, -0.028, 0.0005);
  EXPECT_LT(t.Cnb, 0.0);  // directionally unstable
  EXPECT_NEAR(t.Cmq, -0.246, 0.0005);
  EXPECT_NEAR(t.Cnr, -0.495, 0.0005);
}

// Every fit, over the validity box, against the monomial-table transcription.
TEST(WingedConeTerms, AgreeWithSecondImplementationOverTheValidityBox) {
  using namespace testing;
  for (double M : {4.0, 6.5, 9.94, 15.0, 24.0}) {
    for (double a : {-4.0, -1.0, 0.0, 2.0, 7.5, 12.0}) {
      SCOPED_TRACE(::testing::Message() << "M=" << M << " a=" << a);
      const AeroTerms t = WingedConeTerms(M, a);
      const auto near = [](double lib, double ref) {
        EXPECT_NEAR(lib, ref, 1e-12 * (1.0 + std::abs(ref)));
      };
      near(t.CLa, Eval(kCLa, a, M));
      near(t.CDa, Eval(kCDa, a, M));
      near(t.CYb, Eval(kCYb, a, M));
      near(t.Clb, Eval(kClb, a, M));
      near(t.Clp, Eval(kClp, a, M));
      near(t.Cma, Eval(kCma, a, M));
      near(t.Cmq, Eval(kCmq, a, M));
      near(t.Cnb, Eval(kCnb, a, M));
      near(t.Cnr, Eval(kCnr, a, M));
      near(WingedConeClDaPerDeg(M, a), Eval(kClda, a, M));
      for (double d : {-20.0, -3.6, 0.0, 11.0, 20.0}) {
        const ElevonTerms e = WingedConeElevon(M, a, d);
        const RudderTerms r = WingedConeRudder(M, a, d);
        near(e.CL_e, Eval(kCLe, a, M, d));
        near(e.CD_e, Eval(kCDe, a, M, d));
        near(e.Cm_e, Eval(kCme, a, M, d));
        near(r.CD_r, Eval(kCDr, a, M, d));
        near(r.CY_r, Eval(kCYr, a, M, d));
        near(r.Cn_r, Eval(kCnrudder, a, M, d));
      }
    }
  }
}

// Structure (5) with RE = de + da, LE = de - da and the damping terms.
TEST(WingedConeCoefficients, AssembleStructure5) {
  const double M = 8.0, a_deg = 5.0, beta = 1.5 * kDegToRad, V = 2500.0, b = 0.8, c = 0.7;
  const Eigen::Vector3d pqr(0.3, -0.2, 0.15);
  const double da = 2.0, de = -4.0, dr = 3.0;  // deg
  const AeroCoefficients lib = WingedConeCoefficients(M, a_deg * kDegToRad, beta, pqr, V, b, c,
                                                      Eigen::Vector3d(da, de, dr) * kDegToRad);
  const testing::RefCoefficients ref =
      testing::RefWingedCone(M, a_deg, beta, pqr[0], pqr[1], pqr[2], V, b, c, da, de, dr);
  EXPECT_NEAR(lib.CL, ref.CL, 1e-12);
  EXPECT_NEAR(lib.CD, ref.CD, 1e-12);
  EXPECT_NEAR(lib.CY, ref.CY, 1e-12);
  EXPECT_NEAR(lib.Cl, ref.Cl, 1e-12);
  EXPECT_NEAR(lib.Cm, ref.Cm, 1e-12);
  EXPECT_NEAR(lib.Cn, ref.Cn, 1e-12);
  EXPECT_FALSE(lib.clamped);
}

// Sign conventions NOTES.md states: trailing edge up is positive, dCL/d delta < 0, dCm/d delta > 0.
TEST(WingedConeCoefficients, ElevonSignConventions) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const auto at = [&](double de_deg) {
    return WingedConeCoefficients(9.94, 2.0 * kDegToRad, 0.0, zero, 3000.0, 0.8, 0.8,
                                  Eigen::Vector3d(0.0, de_deg * kDegToRad, 0.0));
  };
  EXPECT_LT(at(5.0).CL, at(0.0).CL);
  EXPECT_GT(at(5.0).Cm, at(0.0).Cm);
}

double TrimElevatorDeg(double M, double alpha_deg) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const auto cm = [&](double de_deg) {
    return WingedConeCoefficients(M, alpha_deg * kDegToRad, 0.0, zero, 3000.0, 0.8, 0.8,
                                  Eigen::Vector3d(0.0, de_deg * kDegToRad, 0.0))
        .Cm;
  };
  double lo = -20.0, hi = 20.0;
  EXPECT_LT(cm(lo) * cm(hi), 0.0);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cm(lo) * cm(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(WingedConeCoefficients, TrimAtTwoDegreesNeedsAboutMinus3point6Elevator) {
  EXPECT_NEAR(TrimElevatorDeg(9.94, 2.0), -3.6, 0.05);
  // At the printed trim, C_m is a small fraction of the untrimmed Cma = 0.00231.
  const AeroCoefficients c =
      WingedConeCoefficients(9.94, 2.0 * kDegToRad, 0.0, Eigen::Vector3d::Zero(), 3000.0, 0.8, 0.8,
                             Eigen::Vector3d(0.0, -3.6 * kDegToRad, 0.0));
  EXPECT_LT(std::abs(c.Cm), 0.01 * 0.00231);
}

TEST(WingedConeCoefficients, ClampingIsReportedAndApplied) {
  const Eigen::Vector3d pqr(0.1, 0.1, 0.1);
  const auto coeff = [&](double M, double a_deg, const Eigen::Vector3d& d_deg) {
    return WingedConeCoefficients(M, a_deg * kDegToRad, 0.01, pqr, 3000.0, 0.8, 0.8,
                                  d_deg * kDegToRad);
  };
  const Eigen::Vector3d d(1.0, -2.0, 3.0);
  EXPECT_FALSE(coeff(9.94, 2.0, d).clamped);
  EXPECT_FALSE(coeff(4.0, 12.0, Eigen::Vector3d(0.0, 20.0, -20.0)).clamped);  // on the edge

  const AeroCoefficients hi_mach = coeff(30.0, 2.0, d);
  EXPECT_TRUE(hi_mach.clamped);
  EXPECT_DOUBLE_EQ(hi_mach.CL, coeff(24.0, 2.0, d).CL);
  EXPECT_TRUE(coeff(3.0, 2.0, d).clamped);

  const AeroCoefficients hi_alpha = coeff(9.94, 15.0, d);
  EXPECT_TRUE(hi_alpha.clamped);
  EXPECT_DOUBLE_EQ(hi_alpha.Cm, coeff(9.94, 12.0, d).Cm);
  EXPECT_TRUE(coeff(9.94, -6.0, d).clamped);

  // RE = de + da = 25 deg is clamped to 20: same as de = 17.5, da = 2.5 (RE 20, LE 15).
  const AeroCoefficients re_sat = coeff(9.94, 2.0, Eigen::Vector3d(5.0, 20.0, 0.0));
  EXPECT_TRUE(re_sat.clamped);
  const AeroCoefficients re_edge = coeff(9.94, 2.0, Eigen::Vector3d(2.5, 17.5, 0.0));
  EXPECT_FALSE(re_edge.clamped);
  EXPECT_NEAR(re_sat.Cm, re_edge.Cm, 1e-15);
  EXPECT_NEAR(re_sat.Cl, re_edge.Cl, 1e-15);

  const AeroCoefficients rudder_sat = coeff(9.94, 2.0, Eigen::Vector3d(0.0, 0.0, -30.0));
  EXPECT_TRUE(rudder_sat.clamped);
  EXPECT_DOUBLE_EQ(rudder_sat.Cn, coeff(9.94, 2.0, Eigen::Vector3d(0.0, 0.0, -20.0)).Cn);
}

TEST(WingedConeCoefficients, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  EXPECT_THROW(WingedConeCoefficients(nan, 0.0, 0.0, z, 3000.0, 0.8, 0.8, z),
               std::invalid_argument);
  EXPECT_THROW(WingedConeCoefficients(9.0, 0.0, 0.0, z, 0.0, 0.8, 0.8, z), std::invalid_argument);
  EXPECT_THROW(
      WingedConeCoefficients(9.0, 0.0, 0.0, z, 3000.0, 0.8, 0.8, Eigen::Vector3d(nan, 0, 0)),
      std::invalid_argument);
}

// Control derivatives by central differences of the reference C_l, C_m, C_n, per radian.
ControlDerivatives FiniteDifferenceDerivatives(double M, double a_deg) {
  const double h_deg = 0.01;
  const auto ref = [&](double da, double de, double dr) {
    return testing::RefWingedCone(M, a_deg, 0.0, 0.0, 0.0, 0.0, 3000.0, 0.8, 0.8, da, de, dr);
  };
  const double per_rad = 1.0 / (2.0 * h_deg * kDegToRad);
  return ControlDerivatives{(ref(h_deg, 0, 0).Cl - ref(-h_deg, 0, 0).Cl) * per_rad,
                            (ref(0, h_deg, 0).Cm - ref(0, -h_deg, 0).Cm) * per_rad,
                            (ref(0, 0, h_deg).Cn - ref(0, 0, -h_deg).Cn) * per_rad};
}

TEST(WingedConeControlDerivatives, EqualFiniteDifferencesOfTheCoefficients) {
  for (double M : {5.0, 9.94, 20.0}) {
    for (double a : {-2.0, 2.0, 10.0}) {
      SCOPED_TRACE(::testing::Message() << "M=" << M << " a=" << a);
      const ControlDerivatives lib = WingedConeControlDerivatives(M, a * kDegToRad);
      const ControlDerivatives fd = FiniteDifferenceDerivatives(M, a);
      EXPECT_NEAR(lib.Cl_da_per_rad, fd.Cl_da_per_rad, 1e-8);
      EXPECT_NEAR(lib.Cm_de_per_rad, fd.Cm_de_per_rad, 1e-8);
      EXPECT_NEAR(lib.Cn_dr_per_rad, fd.Cn_dr_per_rad, 1e-8);
    }
  }
}

TEST(WingedConeControlDerivatives, ClampMachAndAlpha) {
  const ControlDerivatives c = WingedConeControlDerivatives(40.0, 30.0 * kDegToRad);
  const ControlDerivatives edge = WingedConeControlDerivatives(24.0, 12.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(c.Cm_de_per_rad, edge.Cm_de_per_rad);
  EXPECT_DOUBLE_EQ(c.Cn_dr_per_rad, edge.Cn_dr_per_rad);
}

// g2 (13) of the paper's vehicle at 30 km / 3000 m/s, alpha 2 deg: NOTES.md diag(6.9, 3.7, -2.6).
// Q and Mach by hand from the 1976 atmosphere; derivatives from finite differences of the
// reference; chord for pitch.
TEST(WingedConeControlDerivatives, PaperVehicleG2AtTheInitialCondition) {
  const AtmosphereSample atm = StandardAtmosphere1976(30000.0);
  const double V = 3000.0;
  const double Q = 0.5 * atm.density_kgpm3 * V * V;
  const double M = V / atm.speed_of_sound_mps;
  EXPECT_NEAR(Q, 82.8e3, 0.05e3);
  EXPECT_NEAR(M, 9.94, 0.005);

  const VehicleParams v;
  const ControlDerivatives fd = FiniteDifferenceDerivatives(M, 2.0);
  const double S = v.ref_area_m2;
  const double g2_p = Q * S * v.span_m * fd.Cl_da_per_rad / v.Ixx_kgm2;
  const double g2_q = Q * S * v.chord_m * fd.Cm_de_per_rad / v.Iyy_kgm2;
  const double g2_r = Q * S * v.span_m * fd.Cn_dr_per_rad / v.Izz_kgm2;
  EXPECT_NEAR(g2_p, 6.9, 0.05);
  EXPECT_NEAR(g2_q, 3.7, 0.05);
  EXPECT_NEAR(g2_r, -2.6, 0.05);

  const ControlDerivatives lib = WingedConeControlDerivatives(M, 2.0 * kDegToRad);
  EXPECT_NEAR(Q * S * v.span_m * lib.Cl_da_per_rad / v.Ixx_kgm2, g2_p, 1e-6);
  EXPECT_NEAR(Q * S * v.chord_m * lib.Cm_de_per_rad / v.Iyy_kgm2, g2_q, 1e-6);
  EXPECT_NEAR(Q * S * v.span_m * lib.Cn_dr_per_rad / v.Izz_kgm2, g2_r, 1e-6);
}

TEST(WingedConeInputsClamped, AgreesWithTheCoefficientsClampFlag) {
  // Across and around every bound (Mach 4..24, alpha -4..12 deg, each surface +-20 deg, the
  // elevons as de +- da): the cheap check says what the full evaluation reports.
  const double deg = kDegToRad;
  int clamped = 0, total = 0;
  for (double mach : {3.9, 4.0, 9.94, 24.0, 24.1}) {
    for (double alpha : {-4.5 * deg, -4.0 * deg, 2.0 * deg, 12.0 * deg, 12.2 * deg}) {
      for (double da : {-12.0, 0.0, 5.0}) {
        for (double de : {-9.0, 0.0, 15.5}) {
          for (double dr : {-20.5, 3.0, 20.0}) {
            const Eigen::Vector3d d(da * deg, de * deg, dr * deg);
            const bool full = WingedConeCoefficients(mach, alpha, 0.01, Eigen::Vector3d::Zero(),
                                                     3000.0, 0.8, 0.8, d)
                                  .clamped;
            EXPECT_EQ(WingedConeInputsClamped(mach, alpha, d), full)
                << mach << " " << alpha << " " << da << " " << de << " " << dr;
            clamped += full ? 1 : 0;
            ++total;
          }
        }
      }
    }
  }
  EXPECT_GT(clamped, 0);
  EXPECT_LT(clamped, total);
}

}  // namespace aerodynamics_test
}  // namespace hgv::plant
