#include "hgv/controller/ftc_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>  // Matrix3d::inverse

namespace hgv::control {
namespace {

// Below this reciprocal condition number b = g1 g2 is treated as singular (g1 has |det| = sec beta
// >= 1, so this only trips when a control derivative or the dynamic pressure vanishes).
constexpr double kMinRcond = 1e-9;

// Replaces a bad scalar by the last good one and counts it; a good one becomes the last good.
void Keep(double in, double* last_good, double* out, std::uint32_t* count, bool valid = true) {
  if (std::isfinite(in) && valid) {
    *last_good = in;
    *out = in;
  } else {
    *out = *last_good;
    ++*count;
  }
}

void KeepVector(const Eigen::Vector3d& in, Eigen::Vector3d* last_good, Eigen::Vector3d* out,
                std::uint32_t* count) {
  for (int i = 0; i < 3; ++i) Keep(in[i], &(*last_good)[i], &(*out)[i], count);
}

void ZeroInput(ControllerInput* in) {
  in->attitude_rad.setZero();
  in->body_rates_radps.setZero();
  // Zero dynamic pressure makes b singular, so no command is computed from a made-up flight
  // condition; V = 1 only keeps p b/2V finite (it is multiplied by Q = 0).
  in->air_data = plant::AirData{0.0, 0.0, 1.0, 0.0};
  in->reference = Reference{};
}

ControllerGains Validated(const ControllerGains& gains) {
  ValidateGains(gains);
  return gains;
}

}  // namespace

FtcController::FtcController(const ControllerGains& gains, const plant::VehicleParams& nominal,
                             const plant::AeroValidity& validity)
    : gains_(Validated(gains)),
      model_(nominal, validity),
      law_(gains),
      observer1_({gains.observer.l1, gains.observer.l2, gains.observer.l3, gains.observer.p}),
      observer2_({gains.observer.l4, gains.observer.l5, gains.observer.l6, gains.observer.p}),
      differentiator_(gains.differentiator) {
  Reset();
}

Eigen::Matrix3d FtcController::G1(double alpha_rad, double beta_rad) {
  return NominalModel::G1(alpha_rad, beta_rad);
}

Eigen::Matrix3d FtcController::G2(const plant::AirData& air, double alpha_rad) const {
  return model_.G2(air, alpha_rad);
}

void FtcController::Reset() {
  out_ = ControllerOutput{};
  observer1_.Reset();
  observer2_.Reset();
  differentiator_.Reset();
  law_.Reset();
  prev_z2_.setZero();
  filtered_dz2_.setZero();
  last_command_.setZero();
  ZeroInput(&in_);
  ZeroInput(&last_good_);
  last_good_.air_data.mach = model_.validity().mach_min;
  initialized_ = false;
}

void FtcController::Sanitise(const ControllerInput& input) {
  std::uint32_t& n = out_.non_finite_replaced;
  KeepVector(input.attitude_rad, &last_good_.attitude_rad, &in_.attitude_rad, &n);
  KeepVector(input.body_rates_radps, &last_good_.body_rates_radps, &in_.body_rates_radps, &n);
  const plant::AirData& a = input.air_data;
  plant::AirData& g = last_good_.air_data;
  plant::AirData& o = in_.air_data;
  Keep(a.dynamic_pressure_Pa, &g.dynamic_pressure_Pa, &o.dynamic_pressure_Pa, &n,
       a.dynamic_pressure_Pa >= 0.0);
  Keep(a.mach, &g.mach, &o.mach, &n);
  Keep(a.V_mps, &g.V_mps, &o.V_mps, &n, a.V_mps > 0.0);
  Keep(a.gamma_rad, &g.gamma_rad, &o.gamma_rad, &n);
  KeepVector(input.reference.x1d, &last_good_.reference.x1d, &in_.reference.x1d, &n);
  KeepVector(input.reference.x1d_dot, &last_good_.reference.x1d_dot, &in_.reference.x1d_dot, &n);
  KeepVector(input.reference.x1d_ddot, &last_good_.reference.x1d_ddot, &in_.reference.x1d_ddot, &n);
}

void FtcController::Initialise(const Eigen::Vector3d& y1, const Eigen::Vector3d& y2) {
  // z1 = y1, z3 = y2, z2 = z4 = 0: no output error and no prior knowledge of Delta.
  observer1_.Initialize(y1);
  observer2_.Initialize(y2);
  differentiator_.Reset();
  law_.Reset();
  prev_z2_.setZero();
  filtered_dz2_.setZero();
  prev_y1_ = y1;
  prev_y2_ = y2;
  prev_known2_.setZero();
  prev_dt_s_ = 0.0;
  initialized_ = true;
}

void FtcController::AdvanceObservers(const Eigen::Vector3d& y1, const Eigen::Vector3d& y2) {
  const double h_max = gains_.observer.max_substep_s;
  const int n =
      h_max > 0.0 ? std::max(1, static_cast<int>(std::ceil(prev_dt_s_ / h_max - 1e-9))) : 1;
  // The two observers are independent: stepping them in turn lets the CPU overlap their square
  // roots and divisions (the same arithmetic as advancing one after the other).
  // The command was held over the period; a and b are taken at its start, as explicit Euler does.
  const double h = prev_dt_s_ / n;
  for (int j = 0; j < n; ++j) {
    const double tau = static_cast<double>(j) / n;
    observer1_.Step(prev_y1_ + tau * (y1 - prev_y1_), prev_y2_ + tau * (y2 - prev_y2_), h);
    observer2_.Step(prev_y2_ + tau * (y2 - prev_y2_), prev_known2_, h);
  }
}

Eigen::Vector3d FtcController::Dz2Estimate(const Eigen::Vector3d& z2,
                                           const Eigen::Vector3d& z2_rate, double dt_s) {
  switch (gains_.dz2_source) {
    case Dz2Source::kFixedTimeDifferentiator:
      return differentiator_.Update(z2, dt_s);
    case Dz2Source::kFilteredDerivative: {
      // H(s) = s / (tau s + 1) on z2, exact for a piecewise-constant finite difference.
      const Eigen::Vector3d raw = (z2 - prev_z2_) / dt_s;
      filtered_dz2_ +=
          (1.0 - std::exp(-dt_s / gains_.differentiator.filter_tau_s)) * (raw - filtered_dz2_);
      prev_z2_ = z2;
      return filtered_dz2_;
    }
    case Dz2Source::kObserverDirect:
      return z2_rate;
  }
  return Eigen::Vector3d::Zero();
}

// u = -b^-1 v (law (30)); the last command is held when b is singular or u not finite.
Eigen::Vector3d FtcController::SolveCommand(const Eigen::Matrix3d& b, const Eigen::Vector3d& v) {
  Eigen::Vector3d u = last_command_;
  // 3x3: the cofactor inverse and the exact 1-norm reciprocal condition number cost less than an
  // LU with its condition estimate (which was a twentieth of a whole run).
  const Eigen::Matrix3d inverse = b.inverse();
  const double rcond = 1.0 / (b.cwiseAbs().colwise().sum().maxCoeff() *
                              inverse.cwiseAbs().colwise().sum().maxCoeff());
  if (b.allFinite() && inverse.allFinite() && rcond > kMinRcond) {
    u = -(inverse * v);
    if (!u.allFinite()) {
      u = last_command_;
      ++out_.non_finite_replaced;
    }
  } else {
    ++out_.singular_b_held;
  }
  last_command_ = u;
  return u;
}

const ControllerOutput& FtcController::Step(const ControllerInput& input, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    std::ostringstream msg;
    msg << "FtcController::Step: dt_s = " << dt_s << " must be finite and > 0";
    throw std::invalid_argument(msg.str());
  }
  Sanitise(input);
  const Eigen::Vector3d& x1 = in_.attitude_rad;
  const Eigen::Vector3d& x2 = in_.body_rates_radps;
  const Reference& ref = in_.reference;

  // Eq. (17).
  const Eigen::Matrix3d g1 = NominalModel::G1(x1[1], x1[2]);
  const Eigen::Vector3d y1 = x1 - ref.x1d;
  const Eigen::Vector3d y2 = g1 * x2 - ref.x1d_dot;
  if (!initialized_) {
    Initialise(y1, y2);
  } else if (gains_.use_observer) {
    AdvanceObservers(y1, y2);
    // Finite inputs cannot make the states non-finite short of overflow; restart cleanly if so.
    if (!observer1_.s_hat().allFinite() || !observer1_.delta_hat().allFinite() ||
        !observer2_.s_hat().allFinite() || !observer2_.delta_hat().allFinite()) {
      Initialise(y1, y2);
      ++out_.non_finite_replaced;
    }
  }

  Eigen::Vector3d z2 = Eigen::Vector3d::Zero(), z4 = Eigen::Vector3d::Zero();
  Eigen::Vector3d dz2 = Eigen::Vector3d::Zero();
  if (gains_.use_observer) {
    z2 = observer1_.delta_hat();
    z4 = observer2_.delta_hat();
    Eigen::Vector3d z1_rate;
    const Eigen::Vector3d z2_rate = observer1_.Rates(y1, y2, &z1_rate);
    dz2 = Dz2Estimate(z2, z2_rate, dt_s);
  }

  // a and b of (18); alpha_dot and beta_dot for dg1/dt from x1' = g1 x2 + Delta_1 (eq. (16)).
  const NominalModel::Known known = model_.KnownDynamics(x1, x2, in_.air_data, g1 * x2 + z2);
  const Eigen::Vector3d a = known.a0 - ref.x1d_ddot;
  const Eigen::Matrix3d& b = known.b;

  // Manifold (29) and law (30).
  const TerminalSlidingMode::Terms tsm = law_.Evaluate(y1, y2 + z2);
  const Eigen::Vector3d v = a + z4 + dz2 + tsm.v;

  const Eigen::Vector3d u = SolveCommand(b, v);

  // The integral of (29) over the coming period; what the observers need for it.
  law_.Advance(tsm, dt_s);
  const Eigen::Vector3d known2 = a + b * u;
  if (known2.allFinite()) {
    prev_known2_ = known2;
  } else {
    ++out_.non_finite_replaced;  // keep the previous a + b u
  }
  prev_y1_ = y1;
  prev_y2_ = y2;
  prev_dt_s_ = dt_s;
  if (!law_.integral().allFinite() || !differentiator_.derivative().allFinite() ||
      !filtered_dz2_.allFinite()) {
    Initialise(y1, y2);
    ++out_.non_finite_replaced;
  }

  out_.command_rad = u;
  out_.delta1_hat = z2;
  out_.delta3_hat = z4;
  out_.dz2_dt = dz2;
  out_.sliding_S = tsm.S;
  out_.y1 = y1;
  return out_;
}

}  // namespace hgv::control
