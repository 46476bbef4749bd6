#pragma once
// The 6-DOF HGV model: eqs. (1), (2), (3) and the full Euler moment equations (NOTES.md items 3,
// 5), with the winged-cone aerodynamics of structure (5). Flat, non-rotating Earth, uniform
// gravity.

#include <Eigen/Core>

#include "hgv/plant/aerodynamics.h"
#include "hgv/plant/state.h"
#include "hgv/plant/vehicle_params.h"

namespace hgv::plant {

// What an FADS/INS measures besides attitude and rates (NOTES.md item 12).
struct AirData {
  double dynamic_pressure_Pa;
  double mach;
  double V_mps;
  double gamma_rad;
};

class HgvModel {
 public:
  // The plant flies the perturbed vehicle (nominal params scaled by uncertainty); the aerodynamic
  // moment coefficients C_l, C_m, C_n are scaled by their factors.
  HgvModel(const VehicleParams& nominal, const ModelUncertainty& uncertainty,
           const AeroValidity& validity = {});

  // d(state)/dt for actual surface deflections deflection_rad = [da, de, dr]:
  //   eq. (1) with H = -z (H_dot = V sin gamma), eq. (2), eq. (3) as printed (NOTES.md item 3),
  //   Ixx p' = L + (Iyy - Izz) q r, Iyy q' = M + (Izz - Ixx) p r, Izz r' = N + (Ixx - Iyy) p q
  //   with L = Q S b C_l, M = Q S c C_m, N = Q S b C_n (NOTES.md item 5; eq. (4) uses b for all).
  // Throws std::domain_error naming the entry if the state is non-finite, V <= 0, or
  // |beta| or |gamma| is at 90 deg (sec, tan of eqs. (2), (3) blow up there).
  StateVector Derivatives(const StateVector& x, const Eigen::Vector3d& deflection_rad) const;

  // The perturbed model's coefficients of structure (5) at (x, deflection), C_l, C_m, C_n scaled
  // by their factors; `clamped` reports that the fits' validity clamped an input.
  AeroCoefficients Coefficients(const StateVector& x, const Eigen::Vector3d& deflection_rad) const;

  // Q = 0.5 rho(H) V^2, Mach = V / a(H) from the 1976 atmosphere; V and gamma from the state.
  AirData ComputeAirData(const StateVector& x) const;

  // Delta_1 = f_1 of eq. (7) (with C_Y as in eq. (3), NOTES.md item 3) on the true model: the value
  // the observer's z2 estimates. Used for plots and tests, never by the controller.
  // Equals d[mu, alpha, beta]/dt - g1(alpha, beta) [p, q, r] with g1 of eq. (9).
  Eigen::Vector3d TrueDelta1(const StateVector& x, const Eigen::Vector3d& deflection_rad) const;

  const VehicleParams& params() const { return params_; }  // perturbed
  const ModelUncertainty& uncertainty() const { return uncertainty_; }

 private:
  VehicleParams params_;
  ModelUncertainty uncertainty_;
  AeroValidity validity_;
};

}  // namespace hgv::plant
