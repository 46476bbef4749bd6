#pragma once
// The controller's nominal model (NOTES.md item 12): nominal aerodynamic coefficients, nominal mass
// and inertia, measured air data. It supplies g1 (9), g2 (13), f2 (11) and the a, b of (17)-(18):
//   a = dg1/dt x2 + g1 f2 - x1d_ddot   (NOTES.md item 4: g1 f2, the paper prints g2 f2)
//   b = g1 g2.
// The same functions define the "true" Delta_1 and Delta_3 that the histories show beside z2 and
// z4, so that estimate and truth are measured against one nominal model.

#include <Eigen/Core>

#include "hgv/plant/aerodynamics.h"
#include "hgv/plant/hgv_model.h"
#include "hgv/plant/vehicle_params.h"

namespace hgv::control {

class NominalModel {
 public:
  NominalModel(const plant::VehicleParams& nominal, const plant::AeroValidity& validity)
      : params_(nominal), validity_(validity) {}

  // Eq. (9); x1_dot = g1 x2 + f1 (eq. (8)). Independent of mu.
  static Eigen::Matrix3d G1(double alpha_rad, double beta_rad);
  // d(g1)/dt = dg1/dalpha alpha_dot + dg1/dbeta beta_dot.
  static Eigen::Matrix3d G1Dot(double alpha_rad, double beta_rad, double alpha_dot_radps,
                               double beta_dot_radps);

  // Eq. (13): diag(Q S b Cl_da / Ixx, Q S c Cm_de / Iyy, Q S b Cn_dr / Izz), control derivatives
  // per radian at (M, alpha) (the chord, not the span, for pitch).
  Eigen::Matrix3d G2(const plant::AirData& air, double alpha_rad) const;

  // Eq. (11) with the full Euler inertia terms (NOTES.md item 5) and the moments at zero deflection
  // (Cl0, Cm0 = 2 Cm_e(0), Cn0: NOTES.md item 15, a known nominal term):
  //   f_p = (Q S b (Cl0 + Clb beta + Clp p b/2V) + (Iyy - Izz) q r) / Ixx
  //   f_q = (Q S c (Cm0 + Cma + Cmq q c/2V)      + (Izz - Ixx) p r) / Iyy
  //   f_r = (Q S b (Cn0 + Cnb beta + Cnr r b/2V) + (Ixx - Iyy) p q) / Izz
  Eigen::Vector3d F2(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                     const plant::AirData& air) const;

  // dy2/dt = a0 - x1d_ddot + b u + Delta_3 (eqs. (17)-(18)): a0 = dg1/dt x2 + g1 f2 with dg1/dt
  // taken along x1_dot, and b = g1 g2.
  struct Known {
    Eigen::Vector3d a0;
    Eigen::Matrix3d b;
  };
  Known KnownDynamics(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                      const plant::AirData& air, const Eigen::Vector3d& x1_dot) const;

  // Eq. (16): Delta_1 = x1_dot - g1 x2.
  static Eigen::Vector3d Delta1(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                                const Eigen::Vector3d& x1_dot);
  // What KnownDynamics leaves of dy2/dt = dg1/dt x2 + g1 x2_dot (- x1d_ddot) for the command u:
  // Delta_3 = g1 x2_dot + dg1/dt x2 - a0 - b u, all along the given (true) x1_dot, x2_dot.
  Eigen::Vector3d Delta3(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                         const plant::AirData& air, const Eigen::Vector3d& x1_dot,
                         const Eigen::Vector3d& x2_dot, const Eigen::Vector3d& u) const;

  const plant::VehicleParams& params() const { return params_; }
  const plant::AeroValidity& validity() const { return validity_; }

 private:
  plant::VehicleParams params_;
  plant::AeroValidity validity_;
};

}  // namespace hgv::control
