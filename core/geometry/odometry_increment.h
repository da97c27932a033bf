// OdometryIncrement: Thrun's odometry motion parameterisation (rot1, trans, rot2).
#pragma once

#include <cmath>

#include "core/geometry/angles.h"
#include "core/geometry/pose2.h"

namespace salsa::geometry {

struct OdometryIncrement {
  double drot1_rad = 0.0;  // turn towards the direction of travel
  double dtrans_m = 0.0;   // distance travelled
  double drot2_rad = 0.0;  // remaining turn to the final heading
};

// A move shorter than this is a pure rotation: no direction of travel to turn to.
inline constexpr double kPureRotationBelow_m = 1e-12;

// The increment that takes `from` to `to` (Probabilistic Robotics, Table 5.6);
// rotations wrapped by WrapAngle. A pure rotation (dtrans below
// kPureRotationBelow_m) puts the whole turn in drot1, with dtrans and drot2 0.
// The simulator's exact odometry (sim::IncrementBetween) is this function.
inline OdometryIncrement IncrementBetween(const Pose2& from, const Pose2& to) {
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  OdometryIncrement u;
  u.dtrans_m = std::hypot(dx, dy);
  if (u.dtrans_m < kPureRotationBelow_m) {
    u.dtrans_m = 0.0;
    u.drot1_rad = WrapAngle(to.theta_rad - from.theta_rad);
    u.drot2_rad = 0.0;
    return u;
  }
  u.drot1_rad = WrapAngle(std::atan2(dy, dx) - from.theta_rad);
  u.drot2_rad = WrapAngle(to.theta_rad - from.theta_rad - u.drot1_rad);
  return u;
}

// Applies an increment to a pose (the noise-free motion model).
inline Pose2 ApplyIncrement(const Pose2& p, const OdometryIncrement& u) {
  const double heading = p.theta_rad + u.drot1_rad;
  return {p.x_m + u.dtrans_m * std::cos(heading), p.y_m + u.dtrans_m * std::sin(heading),
          WrapAngle(heading + u.drot2_rad)};
}

}  // namespace salsa::geometry
