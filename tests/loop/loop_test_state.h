#pragma once
// The trim-like state the loop tests start from: section V.A's initial condition (H 30 km,
// V 3000 m/s, alpha 2 deg, everything else zero).

#include "hgv/plant/state.h"
#include "hgv/units.h"

namespace hgv::loop {

inline plant::StateVector PaperInitialState() {
  plant::StateVector x = plant::StateVector::Zero();
  x[plant::kH] = 30000.0;
  x[plant::kV] = 3000.0;
  x[plant::kAlpha] = 2.0 * kDegToRad;
  return x;
}

}  // namespace hgv::loop
