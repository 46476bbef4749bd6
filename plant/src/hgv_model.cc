#include "hgv/plant/hgv_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hgv/plant/atmosphere.h"

namespace hgv::plant {
namespace {

// Below this |cos| the sec/tan of eqs. (2), (3) are meaningless for a glider.
constexpr double kMinCos = 1e-6;

const char* StateName(int i) {
  static const char* const kNames[kStateSize] = {"x_m",   "y_m",     "H_m",     "V_mps",
                                                 "gamma", "chi",     "mu",      "alpha",
                                                 "beta",  "p_radps", "q_radps", "r_radps"};
  return kNames[i];
}

void RequirePositive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("HgvModel: VehicleParams::") + name +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

void ValidateParams(const VehicleParams& p) {
  RequirePositive(p.mass_kg, "mass_kg");
  RequirePositive(p.span_m, "span_m");
  RequirePositive(p.chord_m, "chord_m");
  RequirePositive(p.ref_area_m2, "ref_area_m2");
  RequirePositive(p.Ixx_kgm2, "Ixx_kgm2");
  RequirePositive(p.Iyy_kgm2, "Iyy_kgm2");
  RequirePositive(p.Izz_kgm2, "Izz_kgm2");
  if (!std::isfinite(p.gravity_mps2) || p.gravity_mps2 < 0.0) {
    throw std::invalid_argument(
        "HgvModel: VehicleParams::gravity_mps2 must be finite and >= 0, got " +
        std::to_string(p.gravity_mps2));
  }
}

void ValidateValidity(const AeroValidity& v) {
  if (!(v.mach_min < v.mach_max) || !(v.alpha_min_deg < v.alpha_max_deg) ||
      !(v.deflection_max_deg > 0.0)) {
    throw std::invalid_argument(
        "HgvModel: AeroValidity needs mach_min < mach_max, alpha_min_deg < alpha_max_deg and "
        "deflection_max_deg > 0");
  }
}

void ValidateState(const StateVector& x, const Eigen::Vector3d& deflection_rad, double cos_beta,
                   double cos_gamma) {
  for (int i = 0; i < kStateSize; ++i) {
    if (!std::isfinite(x[i])) {
      throw std::domain_error(std::string("HgvModel: state ") + StateName(i) + " is not finite");
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(deflection_rad[i])) {
      throw std::domain_error("HgvModel: deflection_rad[" + std::to_string(i) + "] is not finite");
    }
  }
  if (x[kV] <= 0.0) {
    throw std::domain_error("HgvModel: state V_mps must be > 0, got " + std::to_string(x[kV]));
  }
  if (std::abs(cos_beta) < kMinCos) {
    throw std::domain_error("HgvModel: state beta is at +-90 deg (" + std::to_string(x[kBeta]) +
                            " rad)");
  }
  if (std::abs(cos_gamma) < kMinCos) {
    throw std::domain_error("HgvModel: state gamma is at +-90 deg (" + std::to_string(x[kGamma]) +
                            " rad)");
  }
}

// The sines and cosines every evaluation needs, each computed once (sincos): trigonometry was a
// fifth of a whole run when each term called its own.
struct Trig {
  double sin_gamma, cos_gamma, sin_mu, cos_mu, sin_alpha, cos_alpha, sin_beta, cos_beta;
  double tan_beta, tan_gamma;
};

Trig TrigOf(const StateVector& x) {
  Trig t{};
  t.sin_gamma = std::sin(x[kGamma]);
  t.cos_gamma = std::cos(x[kGamma]);
  t.sin_mu = std::sin(x[kMu]);
  t.cos_mu = std::cos(x[kMu]);
  t.sin_alpha = std::sin(x[kAlpha]);
  t.cos_alpha = std::cos(x[kAlpha]);
  t.sin_beta = std::sin(x[kBeta]);
  t.cos_beta = std::cos(x[kBeta]);
  t.tan_beta = t.sin_beta / t.cos_beta;
  t.tan_gamma = t.sin_gamma / t.cos_gamma;
  return t;
}

// Non-finite entries first: the trigonometry of a NaN is NaN and would pass the |cos| checks.
Trig ValidatedTrig(const StateVector& x, const Eigen::Vector3d& deflection_rad) {
  const Trig t = TrigOf(x);
  ValidateState(x, deflection_rad, t.cos_beta, t.cos_gamma);
  return t;
}

}  // namespace

HgvModel::HgvModel(const VehicleParams& nominal, const ModelUncertainty& uncertainty,
                   const AeroValidity& validity)
    : params_(Perturbed(nominal, uncertainty)), uncertainty_(uncertainty), validity_(validity) {
  ValidateParams(params_);
  ValidateValidity(validity_);
}

AirData HgvModel::ComputeAirData(const StateVector& x) const {
  const AtmosphereSample atm = StandardAtmosphere1976(x[kH]);
  const double V = x[kV];
  return AirData{0.5 * atm.density_kgpm3 * V * V, V / atm.speed_of_sound_mps, V, x[kGamma]};
}

namespace {

AeroCoefficients ScaledCoefficients(const StateVector& x, const Eigen::Vector3d& deflection_rad,
                                    const AirData& air, const VehicleParams& p,
                                    const ModelUncertainty& u, const AeroValidity& validity) {
  AeroCoefficients c = WingedConeCoefficients(air.mach, x[kAlpha], x[kBeta], x.segment<3>(kP),
                                              x[kV], p.span_m, p.chord_m, deflection_rad, validity);
  c.Cl *= u.Cl_factor;
  c.Cm *= u.Cm_factor;
  c.Cn *= u.Cn_factor;
  return c;
}

// f1 of eq. (7), f_beta without cos(beta) as in eq. (3) (NOTES.md item 3).
Eigen::Vector3d F1(const StateVector& x, const VehicleParams& p, double Q,
                   const AeroCoefficients& c, const Trig& t) {
  const double V = x[kV];
  const double m = p.mass_kg, g = p.gravity_mps2, QS = Q * p.ref_area_m2;
  const double f_mu = QS * c.CL / (m * V) * (t.tan_gamma * t.sin_mu + t.tan_beta) +
                      QS * c.CY / (m * V) * t.tan_gamma * t.cos_mu -
                      g / V * t.cos_gamma * t.cos_mu * t.tan_beta;
  const double f_alpha = (m * g * t.cos_gamma * t.cos_mu - QS * c.CL) / (m * V * t.cos_beta);
  const double f_beta = (QS * c.CY + m * g * t.cos_gamma * t.sin_mu) / (m * V);
  return Eigen::Vector3d(f_mu, f_alpha, f_beta);
}

}  // namespace

AeroCoefficients HgvModel::Coefficients(const StateVector& x,
                                        const Eigen::Vector3d& deflection_rad) const {
  ValidatedTrig(x, deflection_rad);
  return ScaledCoefficients(x, deflection_rad, ComputeAirData(x), params_, uncertainty_, validity_);
}

StateVector HgvModel::Derivatives(const StateVector& x,
                                  const Eigen::Vector3d& deflection_rad) const {
  const Trig t = ValidatedTrig(x, deflection_rad);
  const AirData air = ComputeAirData(x);
  const AeroCoefficients c =
      ScaledCoefficients(x, deflection_rad, air, params_, uncertainty_, validity_);

  const VehicleParams& P = params_;
  const double V = x[kV], chi = x[kChi];
  const double p = x[kP], q = x[kQ], r = x[kR];
  const double m = P.mass_kg, g = P.gravity_mps2;
  const double QS = air.dynamic_pressure_Pa * P.ref_area_m2;

  StateVector dx;
  // Eq. (1); H = -z.
  dx[kX] = V * t.cos_gamma * std::cos(chi);
  dx[kY] = V * t.cos_gamma * std::sin(chi);
  dx[kH] = V * t.sin_gamma;
  // Eq. (2).
  dx[kV] = -g * t.sin_gamma - QS * c.CD / m;
  dx[kChi] = QS / (m * V * t.cos_gamma) * (c.CL * t.sin_mu + c.CY * t.cos_mu);
  dx[kGamma] = -g / V * t.cos_gamma + QS / (m * V) * (c.CL * t.cos_mu - c.CY * t.sin_mu);
  // Eq. (3) = eqs. (6), (8): g1 x2 + f1.
  const Eigen::Vector3d f1 = F1(x, P, air.dynamic_pressure_Pa, c, t);
  const double roll_yaw = p * t.cos_alpha + r * t.sin_alpha;
  dx[kMu] = roll_yaw / t.cos_beta + f1[0];
  dx[kAlpha] = q - t.tan_beta * roll_yaw + f1[1];
  dx[kBeta] = -r * t.cos_alpha + p * t.sin_alpha + f1[2];
  // Full Euler equations (NOTES.md item 5); chord for pitch.
  const double Ixx = P.Ixx_kgm2, Iyy = P.Iyy_kgm2, Izz = P.Izz_kgm2;
  dx[kP] = (QS * P.span_m * c.Cl + (Iyy - Izz) * q * r) / Ixx;
  dx[kQ] = (QS * P.chord_m * c.Cm + (Izz - Ixx) * p * r) / Iyy;
  dx[kR] = (QS * P.span_m * c.Cn + (Ixx - Iyy) * p * q) / Izz;
  return dx;
}

Eigen::Vector3d HgvModel::TrueDelta1(const StateVector& x,
                                     const Eigen::Vector3d& deflection_rad) const {
  const Trig t = ValidatedTrig(x, deflection_rad);
  const AirData air = ComputeAirData(x);
  const AeroCoefficients c =
      ScaledCoefficients(x, deflection_rad, air, params_, uncertainty_, validity_);
  return F1(x, params_, air.dynamic_pressure_Pa, c, t);
}

}  // namespace hgv::plant
