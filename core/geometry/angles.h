// Angle helpers shared by the core and the simulator (sim/ may include
// core/geometry/): wrapping and degree conversion.
#pragma once

#include <cmath>
#include <numbers>

namespace salsa::geometry {

inline constexpr double kPi = std::numbers::pi;

// Wraps an angle to (-pi, pi]: the one convention of salsa, so an angle of
// exactly +-pi (an odd multiple of pi) becomes +pi. Exact (std::remainder), so
// an angle already in (-pi, pi] comes back unchanged.
inline double WrapAngle(double a_rad) {
  double w = std::remainder(a_rad, 2.0 * kPi);  // in [-pi, pi]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

inline constexpr double DegToRad(double deg) {
  return deg * kPi / 180.0;
}
inline constexpr double RadToDeg(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace salsa::geometry
