#pragma once
// The one home of pi and the degree/radian factors. SI units and radians inside; degrees only at
// the edges (config, CAN, reports), converted with these.

namespace hgv {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace hgv
