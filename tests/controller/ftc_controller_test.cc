// FtcController: the assembled law (30) against its parts, first-step initialisation, the
// comparison controller, non-finite and singular inputs, and a closed loop on the nominal model
// with a known Delta_1 and an actuator bias (Delta_3 = g1 g2 rho).
#include "hgv/controller/ftc_controller.h"
#include "support/dz2_source_names.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "hgv/controller/vector_ops.h"
#include "hgv/plant/rk4.h"
#include "hgv/units.h"

namespace hgv::control {
namespace ftc_controller_test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ControllerInput GlideInput() {
  ControllerInput in;
  in.attitude_rad = Eigen::Vector3d(1.0 * kDegToRad, 3.0 * kDegToRad, -0.5 * kDegToRad);
  in.body_rates_radps = Eigen::Vector3d(0.01, -0.02, 0.005);
  in.air_data = plant::AirData{82.8e3, 9.94, 3000.0, 0.0};
  in.reference.x1d = Eigen::Vector3d(0.0, 2.0 * kDegToRad, 0.0);
  in.reference.x1d_dot = Eigen::Vector3d(0.001, 0.0, 0.0);
  in.reference.x1d_ddot = Eigen::Vector3d(0.0, 0.002, 0.0);
  return in;
}

TEST(FtcController, RejectsBadGainsAndBadPeriod) {
  ControllerGains g;
  g.observer.l6 = 1.0;
  EXPECT_THROW(FtcController(g, plant::VehicleParams{}), std::invalid_argument);
  FtcController c(ControllerGains{}, plant::VehicleParams{});
  EXPECT_THROW(c.Step(GlideInput(), 0.0), std::invalid_argument);
  EXPECT_THROW(c.Step(GlideInput(), kNaN), std::invalid_argument);
}

TEST(FtcController, FirstStepIsTheLawWithZeroEstimatesAndInitialisesTheObservers) {
  const ControllerGains g;
  FtcController c(g, plant::VehicleParams{});
  const ControllerInput in = GlideInput();
  const double dt = 1e-3;
  const ControllerOutput& out = c.Step(in, dt);

  // Independent assembly of (17), (18), (29), (30) with z2 = z4 = dz2/dt = 0 and zero integral.
  const Eigen::Vector3d x1 = in.attitude_rad, x2 = in.body_rates_radps;
  const Eigen::Matrix3d g1 = NominalModel::G1(x1[1], x1[2]);
  const Eigen::Vector3d y1 = x1 - in.reference.x1d;
  const Eigen::Vector3d y2 = g1 * x2 - in.reference.x1d_dot;
  const Eigen::Vector3d x1_dot = g1 * x2;
  const Eigen::Vector3d a = NominalModel::G1Dot(x1[1], x1[2], x1_dot[1], x1_dot[2]) * x2 +
                            g1 * c.model().F2(x1, x2, in.air_data) - in.reference.x1d_ddot;
  const Eigen::Matrix3d b = g1 * c.G2(in.air_data, x1[1]);
  const Eigen::Vector3d S = y2;
  const Eigen::Vector3d bracket =
      a + g.k1 * Sig(y1, g.r1()) + g.k2 * Sig(y2, g.r2) + g.eta1 * S + g.eta2 * Sig(S, g.r3);
  const Eigen::Vector3d u = -b.inverse() * bracket;
  EXPECT_LT((out.command_rad - u).norm(), 1e-12 * u.norm());
  EXPECT_LT((out.sliding_S - S).norm(), 1e-15);
  EXPECT_EQ(out.y1, y1);
  EXPECT_EQ(out.delta1_hat, Eigen::Vector3d::Zero());
  EXPECT_EQ(out.delta3_hat, Eigen::Vector3d::Zero());
  EXPECT_EQ(out.non_finite_replaced, 0u);
  // z1 = y1, z3 = y2 at the start; with e1 = e2 = 0 the next sample has z1 = y1 + dt y2,
  // z3 = y2 + dt (a + b u) and still z2 = z4 = 0.
  EXPECT_EQ(c.z1(), y1);
  EXPECT_EQ(c.z3(), y2);
  const ControllerOutput& next = c.Step(in, dt);
  EXPECT_LT((c.z1() - (y1 + dt * y2)).norm(), 1e-15);
  EXPECT_LT((c.z3() - (y2 + dt * (a + b * u))).norm(), 1e-12);
  EXPECT_EQ(next.delta1_hat, Eigen::Vector3d::Zero());
  EXPECT_EQ(next.delta3_hat, Eigen::Vector3d::Zero());
}

TEST(FtcController, ComparisonControllerHasZeroEstimates) {
  ControllerGains g;
  g.use_observer = false;
  FtcController c(g, plant::VehicleParams{});
  ControllerInput in = GlideInput();
  for (int k = 0; k < 200; ++k) {
    in.attitude_rad[1] += 1e-5;  // a changing error, so that observers would move if they ran
    const ControllerOutput& out = c.Step(in, 1e-3);
    ASSERT_EQ(out.delta1_hat, Eigen::Vector3d::Zero());
    ASSERT_EQ(out.delta3_hat, Eigen::Vector3d::Zero());
    ASSERT_EQ(out.dz2_dt, Eigen::Vector3d::Zero());
    ASSERT_TRUE(out.command_rad.allFinite());
  }
  // The proposed controller, fed the same inputs, does estimate.
  FtcController proposed(ControllerGains{}, plant::VehicleParams{});
  in = GlideInput();
  for (int k = 0; k < 200; ++k) {
    in.attitude_rad[1] += 1e-5;
    proposed.Step(in, 1e-3);
  }
  EXPECT_GT(proposed.output().delta1_hat.norm(), 1e-3);
}

TEST(FtcController, NonFiniteInputsAreReplacedByTheLastGoodValuesAndCounted) {
  const ControllerGains g;
  FtcController with_bad(g, plant::VehicleParams{}), reference(g, plant::VehicleParams{});
  const ControllerInput good = GlideInput();
  with_bad.Step(good, 1e-3);
  reference.Step(good, 1e-3);

  ControllerInput bad = good;
  bad.attitude_rad[1] = kNaN;
  bad.body_rates_radps[2] = kInf;
  bad.air_data.dynamic_pressure_Pa = kNaN;
  bad.air_data.V_mps = -kInf;
  bad.reference.x1d_ddot[0] = kNaN;
  const ControllerOutput& out = with_bad.Step(bad, 1e-3);
  EXPECT_EQ(out.non_finite_replaced, 5u);
  EXPECT_TRUE(out.command_rad.allFinite());
  // Replacing by the last good values is the same as repeating the good input.
  const ControllerOutput& ref_out = reference.Step(good, 1e-3);
  EXPECT_EQ(out.command_rad, ref_out.command_rad);
  EXPECT_EQ(out.delta1_hat, ref_out.delta1_hat);

  // The count is cumulative; a good input afterwards is used as is.
  with_bad.Step(bad, 1e-3);
  EXPECT_EQ(with_bad.output().non_finite_replaced, 10u);
  with_bad.Step(good, 1e-3);
  EXPECT_EQ(with_bad.output().non_finite_replaced, 10u);
}

TEST(FtcController, AllNonFiniteFromTheStartGivesAZeroCommand) {
  FtcController c(ControllerGains{}, plant::VehicleParams{});
  ControllerInput in;
  in.attitude_rad.setConstant(kNaN);
  in.body_rates_radps.setConstant(kNaN);
  in.air_data = plant::AirData{kNaN, kNaN, kNaN, kNaN};
  in.reference.x1d.setConstant(kNaN);
  in.reference.x1d_dot.setConstant(kNaN);
  in.reference.x1d_ddot.setConstant(kNaN);
  const ControllerOutput& out = c.Step(in, 1e-3);
  EXPECT_EQ(out.non_finite_replaced, 19u);  // 3 + 3 + 4 + 9 components
  EXPECT_EQ(out.command_rad, Eigen::Vector3d::Zero());
  // No dynamic pressure yet: no control authority, b = 0, the (zero) command is held.
  EXPECT_EQ(out.singular_b_held, 1u);
}

TEST(FtcController, SingularBKeepsTheLastCommand) {
  FtcController c(ControllerGains{}, plant::VehicleParams{});
  ControllerInput in = GlideInput();
  const Eigen::Vector3d u0 = c.Step(in, 1e-3).command_rad;
  ASSERT_GT(u0.norm(), 0.0);
  in.air_data.dynamic_pressure_Pa = 0.0;  // finite but no authority
  const ControllerOutput& out = c.Step(in, 1e-3);
  EXPECT_EQ(out.command_rad, u0);
  EXPECT_EQ(out.singular_b_held, 1u);
  EXPECT_EQ(out.non_finite_replaced, 0u);
  c.Reset();
  EXPECT_EQ(c.output().singular_b_held, 0u);
}

// Closed loop on the nominal model with a constant Delta_1 and an actuator bias rho:
//   x1' = g1 x2 + Delta_1,  x2' = f2 + g2 (u + rho),  so Delta_3 = g1 g2 rho.
// Statistics over the last second: the discontinuous observers chatter at the control period, so
// means and maxima say more than one sample.
const Eigen::Vector3d kDelta1(0.02, -0.04, 0.01);
const Eigen::Vector3d kRho(0.5 * kDegToRad, -1.0 * kDegToRad, 0.3 * kDegToRad);

struct LoopResult {
  double y1_max;  // max ||y1|| over the last second
  Eigen::Vector3d y1_mean;
  double z2_mean_error;  // ||mean(z2) - Delta_1||
  double z2_max_error;   // max ||z2 - Delta_1||
  double z4_mean_error, z4_max_error;
  double max_command_rad;  // over the whole run
};

LoopResult CloseTheLoop(const ControllerGains& g, double dt_s, double t_end_s) {
  const plant::VehicleParams vehicle;
  const plant::AirData air{82.8e3, 9.94, 3000.0, 0.0};
  const NominalModel plant_model(vehicle, plant::AeroValidity{});
  FtcController c(g, vehicle);
  using State = Eigen::Matrix<double, 6, 1>;
  State x;
  x << 1.0 * kDegToRad, 3.0 * kDegToRad, -0.5 * kDegToRad, 0.0, 0.0, 0.0;
  ControllerInput in;
  in.air_data = air;
  in.reference.x1d = Eigen::Vector3d(0.0, 2.0 * kDegToRad, 0.0);
  in.reference.x1d_dot.setZero();
  in.reference.x1d_ddot.setZero();
  LoopResult r{0.0, Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0, 0.0, 0.0};
  Eigen::Vector3d z2_sum = Eigen::Vector3d::Zero(), z4_err_sum = Eigen::Vector3d::Zero();
  const long n = std::lround(t_end_s / dt_s), n_last = std::lround(1.0 / dt_s);
  for (long k = 0; k <= n; ++k) {
    in.attitude_rad = x.head<3>();
    in.body_rates_radps = x.tail<3>();
    const ControllerOutput& out = c.Step(in, dt_s);
    const Eigen::Vector3d u = out.command_rad;
    r.max_command_rad = std::fmax(r.max_command_rad, u.cwiseAbs().maxCoeff());
    if (k > n - n_last) {
      const Eigen::Vector3d delta3 =
          NominalModel::G1(x[1], x[2]) * plant_model.G2(air, x[1]) * kRho;
      r.y1_max = std::fmax(r.y1_max, out.y1.norm());
      r.y1_mean += out.y1 / n_last;
      z2_sum += out.delta1_hat / n_last;
      z4_err_sum += (out.delta3_hat - delta3) / n_last;
      r.z2_max_error = std::fmax(r.z2_max_error, (out.delta1_hat - kDelta1).norm());
      r.z4_max_error = std::fmax(r.z4_max_error, (out.delta3_hat - delta3).norm());
    }
    auto f = [&](double, const State& s) {
      const Eigen::Vector3d x1 = s.head<3>(), x2 = s.tail<3>();
      State d;
      d.head<3>() = NominalModel::G1(x1[1], x1[2]) * x2 + kDelta1;
      d.tail<3>() = plant_model.F2(x1, x2, air) + plant_model.G2(air, x1[1]) * (u + kRho);
      return d;
    };
    x = plant::Rk4Step(f, k * dt_s, x, dt_s);
  }
  r.z2_mean_error = (z2_sum - kDelta1).norm();
  r.z4_mean_error = z4_err_sum.norm();
  return r;
}

void Print(const char* name, double dt, const LoopResult& r) {
  std::printf(
      "%s dt %g: max ||y1|| %.2e, ||mean y1|| %.2e rad; z2 error mean %.2e max %.2e; "
      "z4 error mean %.2e max %.2e; max |u| %.3f rad\n",
      name, dt, r.y1_max, r.y1_mean.norm(), r.z2_mean_error, r.z2_max_error, r.z4_mean_error,
      r.z4_max_error, r.max_command_rad);
}

// Without observers, equilibrium of (29)-(30) with y1' = y2 + Delta_1 = 0 needs
// k1 sig(y1, r1) = k2 sig(Delta_1, r2): y1 = (k2/k1)^(1/r1) ||D1||^(r2/r1) D1/||D1||.
Eigen::Vector3d ComparisonEquilibrium(const ControllerGains& g) {
  return std::pow(g.k2 / g.k1, 1.0 / g.r1()) * std::pow(kDelta1.norm(), g.r2 / g.r1()) *
         kDelta1.normalized();
}

TEST(FtcController, ObserversRemoveTheSteadyErrorOfTheComparisonController) {
  ControllerGains g;
  g.r1_rule = R1Rule::kHomogeneous;  // finite-time manifold, so that 10 s reach the equilibria
  const double dt = 1e-3;
  const LoopResult proposed = CloseTheLoop(g, dt, 10.0);
  g.use_observer = false;
  const LoopResult comparison = CloseTheLoop(g, dt, 10.0);
  Print("proposed", dt, proposed);
  Print("comparison", dt, comparison);
  // The observers estimate Delta_1 and Delta_3 to the resolution of the explicit-Euler observer,
  // whose z' = -l e/||e|| moves by l dt per period.
  EXPECT_LT(proposed.z2_mean_error, g.observer.l3 * dt);
  EXPECT_LT(proposed.z2_max_error, 2.0 * g.observer.l3 * dt);
  EXPECT_LT(proposed.z4_mean_error, g.observer.l6 * dt);
  EXPECT_LT(proposed.z4_max_error, 2.0 * g.observer.l6 * dt);
  const Eigen::Vector3d y1_eq = ComparisonEquilibrium(g);
  EXPECT_LT((comparison.y1_mean - y1_eq).norm(), 0.05 * y1_eq.norm())
      << "comparison y1 = " << comparison.y1_mean.transpose() << ", predicted "
      << y1_eq.transpose();
  EXPECT_LT(proposed.y1_max, 0.01 * y1_eq.norm());
}

class Dz2Sources : public ::testing::TestWithParam<Dz2Source> {};

TEST_P(Dz2Sources, EveryDz2SourceClosesTheLoopAtEveryControlPeriod) {
  for (double dt : {1e-3, 2e-3, 5e-3}) {
    ControllerGains g;
    g.dz2_source = GetParam();
    g.r1_rule = R1Rule::kHomogeneous;
    const LoopResult r = CloseTheLoop(g, dt, 10.0);
    const bool direct = GetParam() == Dz2Source::kObserverDirect;
    Print(direct                                         ? "direct"
          : GetParam() == Dz2Source::kFilteredDerivative ? "filtered"
                                                         : "differentiator",
          dt, r);
    const double y1_eq = ComparisonEquilibrium(g).norm();
    // Better than the comparison controller at every period; much better at 1 ms, where the
    // observers' resolution l dt is small against Delta.
    EXPECT_LT(r.y1_max, (dt < 1.5e-3 ? 0.05 : 0.75) * y1_eq) << "dt = " << dt;
    EXPECT_LT(r.z2_mean_error, 1.5 * g.observer.l3 * dt) << "dt = " << dt;
    EXPECT_LT(r.z4_mean_error, g.observer.l6 * dt) << "dt = " << dt;
    // Using z2' directly puts the observer's switching, l3 b^-1 ~ 1.4 rad, into the command.
    if (!direct) {
      EXPECT_LT(r.max_command_rad, 0.5) << "dt = " << dt;
    }
  }
}
TEST(FtcController, ObserverSubstepsRecoverTheAccuracyAtTheLongestPeriod) {
  ControllerGains g;
  g.r1_rule = R1Rule::kHomogeneous;
  const double dt = 5e-3;
  const LoopResult single = CloseTheLoop(g, dt, 10.0);
  g.observer.max_substep_s = 1e-4;
  const LoopResult substepped = CloseTheLoop(g, dt, 10.0);
  Print("one observer step per period", dt, single);
  Print("observer substeps of 0.1 ms", dt, substepped);
  EXPECT_LT(substepped.z2_mean_error, 0.1 * single.z2_mean_error);
  EXPECT_LT(substepped.y1_max, 0.1 * single.y1_max);
  EXPECT_LT(substepped.y1_max, 0.05 * ComparisonEquilibrium(g).norm());
}

INSTANTIATE_TEST_SUITE_P(All, Dz2Sources, test::kAllDz2Sources, test::Dz2SourceTestName);

}  // namespace ftc_controller_test
}  // namespace hgv::control
