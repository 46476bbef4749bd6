#pragma once
// NASA winged-cone hypersonic aerodynamic fits (NOTES.md), mapped onto the paper's structure (5).
// Inside the fits alpha and deflections are in degrees; this interface takes radians and converts.

#include <Eigen/Core>

namespace hgv::plant {

// Validity of the fits; inputs outside are clamped (and the clamp is reported).
struct AeroValidity {
  double mach_min = 4.0;
  double mach_max = 24.0;
  double alpha_min_deg = -4.0;
  double alpha_max_deg = 12.0;
  double deflection_max_deg = 20.0;
};

// The individual fit terms, each as NOTES.md defines it (alpha, M inputs after clamping).
// Per-rad-of-beta derivatives for CYb, Clb, Cnb; per-deg-of-da for Cl_da; elevon terms for one
// elevon at the given deflection.
struct AeroTerms {
  double CLa, CDa, CYb, Clb, Clp, Cma, Cmq, Cnb, Cnr;
};
// Evaluates the polynomials at the given (M, alpha) as they are, without clamping: callers pass
// clamped inputs (WingedConeCoefficients and WingedConeControlDerivatives do).
AeroTerms WingedConeTerms(double mach, double alpha_deg);

// Surface increments of one elevon (NOTES.md CL_e, CD_e, Cm_e) and of the rudder (CD_r, CY_r,
// Cn_r) at deflection_deg; Cl_da per degree of da. Unclamped, like WingedConeTerms.
struct ElevonTerms {
  double CL_e, CD_e, Cm_e;
};
ElevonTerms WingedConeElevon(double mach, double alpha_deg, double deflection_deg);
struct RudderTerms {
  double CD_r, CY_r, Cn_r;
};
RudderTerms WingedConeRudder(double mach, double alpha_deg, double deflection_deg);
double WingedConeClDaPerDeg(double mach, double alpha_deg);

// The moment coefficients the surfaces give at zero deflection (all three at 0 deg): C_l, C_m, C_n
// of structure (5) less their beta, damping and deflection-proportional parts. Only the elevons
// have one (2 Cm_e(0)); the rudder's and the aileron's vanish at zero. A known nominal term that
// eq. (11), read literally, leaves out (NOTES.md item 15). Unclamped, like WingedConeTerms.
struct ZeroDeflectionMoments {
  double Cl0, Cm0, Cn0;
};
ZeroDeflectionMoments WingedConeZeroDeflectionMoments(double mach, double alpha_deg);

// Total coefficients of structure (5).
struct AeroCoefficients {
  double CL, CD, CY, Cl, Cm, Cn;
  bool clamped;  // true if mach, alpha or a deflection was outside AeroValidity
};

// deflection_rad = [delta_a, delta_e, delta_r] (paper's inputs; RE = de + da, LE = de - da).
// p,q,r in rad/s; damping terms use p b/2V, q c/2V, r b/2V.
// Mach, alpha and each surface (RE, LE, rudder) are clamped to `validity`; the aileron term then
// uses the achieved da = (RE - LE)/2. beta is not clamped. Throws std::invalid_argument for
// non-finite inputs or V_mps <= 0.
AeroCoefficients WingedConeCoefficients(double mach, double alpha_rad, double beta_rad,
                                        const Eigen::Vector3d& body_rates_radps, double V_mps,
                                        double span_m, double chord_m,
                                        const Eigen::Vector3d& deflection_rad,
                                        const AeroValidity& validity = {});

// Whether WingedConeCoefficients would clamp these inputs (its `clamped`), without evaluating the
// fits: the loop asks every control step.
bool WingedConeInputsClamped(double mach, double alpha_rad, const Eigen::Vector3d& deflection_rad,
                             const AeroValidity& validity = {});

// Control derivatives dC_l/d da, dC_m/d de, dC_n/d dr at (M, alpha), per radian (x 180/pi),
// evaluated about zero deflection: the entries of g2 (13). dC_m/d de is the d-coefficient of Cm_e
// taken twice (both elevons move with de). Mach and alpha are clamped to `validity`.
struct ControlDerivatives {
  double Cl_da_per_rad, Cm_de_per_rad, Cn_dr_per_rad;
};
ControlDerivatives WingedConeControlDerivatives(double mach, double alpha_rad,
                                                const AeroValidity& validity = {});

}  // namespace hgv::plant
