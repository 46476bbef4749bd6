#pragma once
// Vehicle data of the paper, section V.A, and the model-uncertainty factors of section V.B(2).

namespace hgv::plant {

// Geometric and mass properties (SI). Defaults are the paper's vehicle (section V.A).
struct VehicleParams {
  double mass_kg = 641.7;
  double span_m = 0.8;   // b-bar
  double chord_m = 0.8;  // c-bar
  double ref_area_m2 = 0.5024;
  double Ixx_kgm2 = 65.12;
  double Iyy_kgm2 = 247.26;
  double Izz_kgm2 = 247.26;
  double gravity_mps2 = 9.80665;  // uniform gravity, as the paper assumes
};

// Multiplicative dispersions the plant runs with while the controller keeps the nominal model
// (NOTES.md item 12). 1.0 everywhere is the nominal vehicle.
struct ModelUncertainty {
  double Cl_factor = 1.0;
  double Cm_factor = 1.0;
  double Cn_factor = 1.0;
  double Ixx_factor = 1.0;
  double Iyy_factor = 1.0;
  double Izz_factor = 1.0;
  double mass_factor = 1.0;
};

// The perturbed vehicle: inertias and mass scaled by their factors.
VehicleParams Perturbed(const VehicleParams& nominal, const ModelUncertainty& uncertainty);

}  // namespace hgv::plant
