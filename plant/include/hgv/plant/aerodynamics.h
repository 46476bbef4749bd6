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
AeroTerms WingedConeTerms(double mach, double alpha_deg);

// Total coefficients of structure (5).
struct AeroCoefficients {
  double CL, CD, CY, Cl, Cm, Cn;
  bool clamped;  // true if mach, alpha or a deflection was outside AeroValidity
};

// deflection_rad = [delta_a, delta_e, delta_r] (paper's inputs; RE = de + da, LE = de - da).
// p,q,r in rad/s; damping terms use p b/2V, q c/2V, r b/2V.
AeroCoefficients WingedConeCoefficients(double mach, double alpha_rad, double beta_rad,
                                        const Eigen::Vector3d& body_rates_radps, double V_mps,
                                        double span_m, double chord_m,
                                        const Eigen::Vector3d& deflection_rad,
                                        const AeroValidity& validity = {});

// Control derivatives dC_l/d da, dC_m/d de, dC_n/d dr at (M, alpha), per radian (x 57.2958),
// evaluated about zero deflection: the entries of g2 (13).
struct ControlDerivatives {
  double Cl_da_per_rad, Cm_de_per_rad, Cn_dr_per_rad;
};
ControlDerivatives WingedConeControlDerivatives(double mach, double alpha_rad,
                                                const AeroValidity& validity = {});

}  // namespace hgv::plant
