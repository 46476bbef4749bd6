#include "hgv/plant/aerodynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hgv/units.h"

namespace hgv::plant {
namespace {

// hgv::kRadToDeg is the exact 180/pi (NOTES.md rounds it to 57.2958), so that g2 u equals the
// linear part of the coefficients this file computes from radians.

void RequireFinite(double value, const char* function, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string(function) + ": " + name + " is not finite (" +
                                std::to_string(value) + ")");
  }
}

// Clamps value into [lo, hi] and records whether it had to. A bound met exactly in degrees comes
// back from radians a few ulps off; that is not worth reporting as leaving the fits' validity.
double ClampInto(double value, double lo, double hi, bool* clamped) {
  const double c = std::clamp(value, lo, hi);
  if (std::abs(c - value) > 1e-9 * (1.0 + std::abs(value))) *clamped = true;
  return c;
}

// Mach, alpha and each surface (RE, LE, rudder) clamped to the fits' validity, in the fits' units.
struct FitInputs {
  double M, a, re, le, dr;
  bool clamped;
};

FitInputs ClampedInputs(double mach, double alpha_rad, const Eigen::Vector3d& deflection_rad,
                        const AeroValidity& validity) {
  FitInputs in{};
  in.clamped = false;
  in.M = ClampInto(mach, validity.mach_min, validity.mach_max, &in.clamped);
  in.a =
      ClampInto(alpha_rad * kRadToDeg, validity.alpha_min_deg, validity.alpha_max_deg, &in.clamped);
  const double da_deg = deflection_rad[0] * kRadToDeg;
  const double de_deg = deflection_rad[1] * kRadToDeg;
  const double dmax = validity.deflection_max_deg;
  in.re = ClampInto(de_deg + da_deg, -dmax, dmax, &in.clamped);
  in.le = ClampInto(de_deg - da_deg, -dmax, dmax, &in.clamped);
  in.dr = ClampInto(deflection_rad[2] * kRadToDeg, -dmax, dmax, &in.clamped);
  return in;
}

}  // namespace

bool WingedConeInputsClamped(double mach, double alpha_rad, const Eigen::Vector3d& deflection_rad,
                             const AeroValidity& validity) {
  return ClampedInputs(mach, alpha_rad, deflection_rad, validity).clamped;
}

// Term by term as NOTES.md prints the fits; (aM)^2 is (alpha*M)^2 and so on.
AeroTerms WingedConeTerms(double M, double a) {
  const double a2 = a * a, a3 = a2 * a, a4 = a3 * a, a5 = a4 * a;
  const double M2 = M * M, M3 = M2 * M, M4 = M3 * M, M5 = M4 * M;
  const double aM = a * M;
  const double aM2 = aM * aM, aM3 = aM2 * aM, aM4 = aM3 * aM, aM5 = aM4 * aM;
  const double aM_2 = a * M2;   // a M^2
  const double a2M = a2 * M;    // a^2 M
  const double a2M2 = a2 * M2;  // a^2 M^2

  AeroTerms t{};
  t.CLa = -8.19E-02 + 4.70E-02 * M + 1.86E-02 * a - 4.73E-04 * aM - 9.19E-03 * M2 - 1.52E-04 * a2 +
          5.99E-07 * aM2 + 7.74E-04 * M3 + 4.08E-06 * a3 - 2.93E-05 * M4 - 3.91E-07 * a4 +
          4.12E-07 * M5 + 1.30E-08 * a5;
  t.CDa = 8.717E-02 - 3.307E-02 * M + 3.179E-03 * a - 1.250E-04 * aM + 5.036E-03 * M2 -
          1.100E-03 * a2 + 1.405E-07 * aM2 - 3.658E-04 * M3 + 3.175E-04 * a3 + 1.274E-05 * M4 -
          2.985E-05 * a4 - 1.705E-07 * M5 + 9.766E-07 * a5;
  t.CYb = -2.9253E-01 * M + 2.8803E-03 * a - 2.8943E-04 * aM + 5.4822E-02 * M2 + 7.3535E-04 * a2 -
          4.6490E-09 * aM_2 * aM_2 - 2.0675E-08 * a2M * a2M + 4.6205E-06 * aM2 +
          2.6144E-11 * a2M2 * a2M2 - 4.3203E-03 * M3 - 3.7405E-04 * a3 + 1.5495E-04 * M4 +
          2.8183E-05 * a4 - 2.0829E-06 * M5 - 5.2083E-07 * a5;
  t.Clb = -1.402E-01 + 3.326E-02 * M - 7.590E-04 * a + 8.596E-06 * aM - 3.794E-03 * M2 +
          2.354E-06 * a2 - 1.044E-08 * aM2 + 2.219E-04 * M3 - 6.462E-06 * M4 + 7.419E-08 * M5;
  t.Clp = -2.99E-01 + 7.47E-02 * M + 1.38E-03 * a - 8.78E-05 * aM - 9.13E-03 * M2 - 2.04E-04 * a2 -
          1.52E-07 * aM2 + 5.73E-04 * M3 - 3.86E-05 * a3 - 1.79E-05 * M4 + 4.21E-06 * a4 +
          2.20E-07 * M5 - 1.15E-07 * a5;
  t.Cma = -2.192E-02 + 7.739E-03 * M - 2.260E-03 * a + 1.808E-04 * aM - 8.849E-04 * M2 +
          2.616E-04 * a2 - 2.880E-07 * aM2 + 4.617E-05 * M3 - 7.887E-05 * a3 - 1.143E-06 * M4 +
          8.288E-06 * a4 + 1.082E-08 * M5 - 2.789E-07 * a5;
  t.Cmq = -1.36 + 3.86E-01 * M + 7.85E-04 * a + 1.40E-04 * aM - 5.42E-02 * M2 + 2.36E-03 * a2 -
          1.95E-06 * aM2 + 3.80E-03 * M3 - 1.48E-03 * a3 - 1.30E-04 * M4 + 1.69E-04 * a4 +
          1.71E-06 * M5 - 5.93E-06 * a5;
  t.Cnb = 6.998E-04 * a + 5.9115E-02 * M - 7.525E-05 * aM + 2.516E-04 * a2 - 1.4824E-02 * M2 -
          2.1924E-07 * aM2 - 1.0777E-04 * a3 + 1.2692E-03 * M3 + 1.0707E-08 * aM3 +
          9.4989E-06 * a4 - 4.7098E-05 * M4 - 5.5472E-11 * aM4 - 2.5953E-07 * a5 + 6.4284E-07 * M5 +
          8.5863E-14 * aM5;
  t.Cnr = -2.41 + 5.96E-01 * M - 2.74E-03 * a + 2.09E-04 * aM - 7.57E-02 * M2 + 1.15E-03 * a2 -
          6.53E-08 * aM2 + 4.90E-03 * M3 - 3.87E-04 * a3 - 1.57E-04 * M4 + 3.60E-05 * a4 +
          1.96E-06 * M5 - 1.18E-06 * a5;
  return t;
}

ElevonTerms WingedConeElevon(double M, double a, double d) {
  const double aM = a * M;
  const double aMd = aM * d;
  ElevonTerms e{};
  e.CL_e = -1.45E-05 + 1.01E-04 * a + 7.10E-06 * M - 4.14E-04 * d - 3.51E-06 * a * d +
           4.70E-06 * aM + 8.72E-06 * M * d - 1.70E-07 * aMd;
  e.CD_e = 4.5548E-04 + 2.5411E-05 * a - 1.1436E-04 * M + 3.2187E-06 * a * a + 3.0140E-06 * M * M -
           3.6417E-05 * d - 5.3015E-07 * aMd + 6.9629E-06 * d * d + 2.1026E-12 * aMd * aMd;
  e.Cm_e = -5.67E-05 - 6.59E-05 * a - 1.51E-06 * M + 2.89E-04 * d + 4.48E-06 * a * d -
           4.46E-06 * aM - 5.87E-06 * M * d + 9.72E-08 * aMd;
  return e;
}

RudderTerms WingedConeRudder(double M, double a, double d) {
  const double aMd = a * M * d;
  RudderTerms r{};
  r.CD_r = 7.50E-04 - 2.29E-05 * a - 9.69E-05 * M + 8.76E-07 * a * a + 2.70E-06 * M * M -
           1.83E-06 * d + 9.13E-09 * aMd + 1.97E-06 * d * d - 1.77E-11 * aMd * aMd;
  r.CY_r = 3.84E-04 * d - 1.17E-05 * a * d - 1.07E-05 * M * d + 2.60E-07 * aMd;
  r.Cn_r = -5.28E-04 * d + 1.39E-05 * a * d + 1.65E-05 * M * d - 3.13E-07 * aMd;
  return r;
}

double WingedConeClDaPerDeg(double M, double a) {
  return 2.0 * (1.170E-04 + 2.794E-08 * a * M);
}

ZeroDeflectionMoments WingedConeZeroDeflectionMoments(double M, double a) {
  const ElevonTerms elevon = WingedConeElevon(M, a, 0.0);  // RE = LE = 0
  const RudderTerms rudder = WingedConeRudder(M, a, 0.0);
  // C_l has no surface term but Cl_da da, zero at da = 0.
  return {0.0, 2.0 * elevon.Cm_e, rudder.Cn_r};
}

AeroCoefficients WingedConeCoefficients(double mach, double alpha_rad, double beta_rad,
                                        const Eigen::Vector3d& body_rates_radps, double V_mps,
                                        double span_m, double chord_m,
                                        const Eigen::Vector3d& deflection_rad,
                                        const AeroValidity& validity) {
  constexpr const char* kFn = "WingedConeCoefficients";
  RequireFinite(mach, kFn, "mach");
  RequireFinite(alpha_rad, kFn, "alpha_rad");
  RequireFinite(beta_rad, kFn, "beta_rad");
  RequireFinite(V_mps, kFn, "V_mps");
  for (int i = 0; i < 3; ++i) {
    RequireFinite(body_rates_radps[i], kFn, "body_rates_radps");
    RequireFinite(deflection_rad[i], kFn, "deflection_rad");
  }
  if (V_mps <= 0.0) {
    throw std::invalid_argument(std::string(kFn) +
                                ": V_mps must be > 0 for the damping terms, got " +
                                std::to_string(V_mps));
  }

  const FitInputs in = ClampedInputs(mach, alpha_rad, deflection_rad, validity);
  const double M = in.M, a = in.a, re = in.re, le = in.le, dr = in.dr;
  // The aileron moment follows what the elevons achieve once clamped.
  const double da_achieved = 0.5 * (re - le);

  const AeroTerms t = WingedConeTerms(M, a);
  const ElevonTerms right = WingedConeElevon(M, a, re);
  const ElevonTerms left = WingedConeElevon(M, a, le);
  const RudderTerms rudder = WingedConeRudder(M, a, dr);

  const double p_hat = body_rates_radps[0] * span_m / (2.0 * V_mps);
  const double q_hat = body_rates_radps[1] * chord_m / (2.0 * V_mps);
  const double r_hat = body_rates_radps[2] * span_m / (2.0 * V_mps);

  AeroCoefficients c{};
  c.CL = t.CLa + right.CL_e + left.CL_e;
  c.CD = t.CDa + right.CD_e + left.CD_e + rudder.CD_r;
  c.CY = t.CYb * beta_rad + rudder.CY_r;
  c.Cl = t.Clb * beta_rad + WingedConeClDaPerDeg(M, a) * da_achieved + t.Clp * p_hat;
  c.Cm = t.Cma + right.Cm_e + left.Cm_e + t.Cmq * q_hat;
  c.Cn = t.Cnb * beta_rad + rudder.Cn_r + t.Cnr * r_hat;
  c.clamped = in.clamped;
  return c;
}

ControlDerivatives WingedConeControlDerivatives(double mach, double alpha_rad,
                                                const AeroValidity& validity) {
  constexpr const char* kFn = "WingedConeControlDerivatives";
  RequireFinite(mach, kFn, "mach");
  RequireFinite(alpha_rad, kFn, "alpha_rad");
  const double M = std::clamp(mach, validity.mach_min, validity.mach_max);
  const double a =
      std::clamp(alpha_rad * kRadToDeg, validity.alpha_min_deg, validity.alpha_max_deg);
  const double aM = a * M;

  ControlDerivatives d{};
  d.Cl_da_per_rad = WingedConeClDaPerDeg(M, a) * kRadToDeg;
  // d/d(de) of Cm_e(de + da) + Cm_e(de - da) at zero deflection: both elevons' d-coefficient.
  d.Cm_de_per_rad = 2.0 * (2.89E-04 + 4.48E-06 * a - 5.87E-06 * M + 9.72E-08 * aM) * kRadToDeg;
  d.Cn_dr_per_rad = (-5.28E-04 + 1.39E-05 * a + 1.65E-05 * M - 3.13E-07 * aM) * kRadToDeg;
  return d;
}

}  // namespace hgv::plant
