#include "hgv/controller/nominal_model.h"

#include <algorithm>
#include <cmath>

#include "hgv/units.h"

namespace hgv::control {
namespace {

// cos, sin of alpha and sec, tan of beta: g1 and dg1/dt share them.
struct AngleTrig {
  double ca, sa, secb, tanb;
};

AngleTrig TrigOf(double alpha_rad, double beta_rad) {
  return {std::cos(alpha_rad), std::sin(alpha_rad), 1.0 / std::cos(beta_rad), std::tan(beta_rad)};
}

Eigen::Matrix3d G1Of(const AngleTrig& t) {
  Eigen::Matrix3d g;
  g << t.secb * t.ca, 0.0, t.secb * t.sa,   //
      -t.tanb * t.ca, 1.0, -t.tanb * t.sa,  //
      t.sa, 0.0, -t.ca;
  return g;
}

Eigen::Matrix3d G1DotOf(const AngleTrig& t, double alpha_dot_radps, double beta_dot_radps) {
  Eigen::Matrix3d d_alpha;
  d_alpha << -t.secb * t.sa, 0.0, t.secb * t.ca,  //
      t.tanb * t.sa, 0.0, -t.tanb * t.ca,         //
      t.ca, 0.0, t.sa;
  // d(sec)/dbeta = sec tan, d(tan)/dbeta = sec^2.
  Eigen::Matrix3d d_beta;
  d_beta << t.secb * t.tanb * t.ca, 0.0, t.secb * t.tanb * t.sa,  //
      -t.secb * t.secb * t.ca, 0.0, -t.secb * t.secb * t.sa,      //
      0.0, 0.0, 0.0;
  return alpha_dot_radps * d_alpha + beta_dot_radps * d_beta;
}

}  // namespace

Eigen::Matrix3d NominalModel::G1(double alpha_rad, double beta_rad) {
  return G1Of(TrigOf(alpha_rad, beta_rad));
}

Eigen::Matrix3d NominalModel::G1Dot(double alpha_rad, double beta_rad, double alpha_dot_radps,
                                    double beta_dot_radps) {
  return G1DotOf(TrigOf(alpha_rad, beta_rad), alpha_dot_radps, beta_dot_radps);
}

Eigen::Matrix3d NominalModel::G2(const plant::AirData& air, double alpha_rad) const {
  const plant::ControlDerivatives cd =
      plant::WingedConeControlDerivatives(air.mach, alpha_rad, validity_);
  const double qs = air.dynamic_pressure_Pa * params_.ref_area_m2;
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
  g(0, 0) = qs * params_.span_m * cd.Cl_da_per_rad / params_.Ixx_kgm2;
  g(1, 1) = qs * params_.chord_m * cd.Cm_de_per_rad / params_.Iyy_kgm2;
  g(2, 2) = qs * params_.span_m * cd.Cn_dr_per_rad / params_.Izz_kgm2;
  return g;
}

Eigen::Vector3d NominalModel::F2(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                                 const plant::AirData& air) const {
  // The fits are only valid inside AeroValidity; clamp as the plant does.
  const double mach = std::clamp(air.mach, validity_.mach_min, validity_.mach_max);
  const double alpha_deg =
      std::clamp(x1[1] * kRadToDeg, validity_.alpha_min_deg, validity_.alpha_max_deg);
  const plant::AeroTerms t = plant::WingedConeTerms(mach, alpha_deg);
  const plant::ZeroDeflectionMoments zero = plant::WingedConeZeroDeflectionMoments(mach, alpha_deg);
  const double beta = x1[2];
  const double p = x2[0], q = x2[1], r = x2[2];
  const double b = params_.span_m, c = params_.chord_m;
  const double two_v = 2.0 * air.V_mps;
  const double qs = air.dynamic_pressure_Pa * params_.ref_area_m2;
  const double Cl = zero.Cl0 + t.Clb * beta + t.Clp * p * b / two_v;
  const double Cm = zero.Cm0 + t.Cma + t.Cmq * q * c / two_v;
  const double Cn = zero.Cn0 + t.Cnb * beta + t.Cnr * r * b / two_v;
  const double Ixx = params_.Ixx_kgm2, Iyy = params_.Iyy_kgm2, Izz = params_.Izz_kgm2;
  return Eigen::Vector3d((qs * b * Cl + (Iyy - Izz) * q * r) / Ixx,
                         (qs * c * Cm + (Izz - Ixx) * p * r) / Iyy,
                         (qs * b * Cn + (Ixx - Iyy) * p * q) / Izz);
}

NominalModel::Known NominalModel::KnownDynamics(const Eigen::Vector3d& x1,
                                                const Eigen::Vector3d& x2,
                                                const plant::AirData& air,
                                                const Eigen::Vector3d& x1_dot) const {
  const AngleTrig t = TrigOf(x1[1], x1[2]);
  const Eigen::Matrix3d g1 = G1Of(t);
  const Eigen::Matrix3d g1_dot = G1DotOf(t, x1_dot[1], x1_dot[2]);
  return {g1_dot * x2 + g1 * F2(x1, x2, air), g1 * G2(air, x1[1])};
}

Eigen::Vector3d NominalModel::Delta1(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                                     const Eigen::Vector3d& x1_dot) {
  return x1_dot - G1(x1[1], x1[2]) * x2;
}

Eigen::Vector3d NominalModel::Delta3(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                                     const plant::AirData& air, const Eigen::Vector3d& x1_dot,
                                     const Eigen::Vector3d& x2_dot,
                                     const Eigen::Vector3d& u) const {
  const Known k = KnownDynamics(x1, x2, air, x1_dot);
  const Eigen::Matrix3d g1_dot = G1Dot(x1[1], x1[2], x1_dot[1], x1_dot[2]);
  return G1(x1[1], x1[2]) * x2_dot + g1_dot * x2 - k.a0 - k.b * u;
}

}  // namespace hgv::control
