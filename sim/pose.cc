#include "sim/pose.h"

#include <cmath>
#include <numbers>

namespace salsa::sim {

double WrapAngle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

OdometryReading IncrementBetween(const Pose2D& from, const Pose2D& to) {
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  const double dtrans = std::hypot(dx, dy);
  OdometryReading r;
  if (dtrans < 1e-12) {
    r.drot1_rad = WrapAngle(to.theta_rad - from.theta_rad);
    return r;
  }
  r.dtrans_m = dtrans;
  r.drot1_rad = WrapAngle(std::atan2(dy, dx) - from.theta_rad);
  r.drot2_rad = WrapAngle(to.theta_rad - from.theta_rad - r.drot1_rad);
  return r;
}

Pose2D ApplyIncrement(const Pose2D& pose, const OdometryReading& inc) {
  const double heading = pose.theta_rad + inc.drot1_rad;
  Pose2D out;
  out.x_m = pose.x_m + inc.dtrans_m * std::cos(heading);
  out.y_m = pose.y_m + inc.dtrans_m * std::sin(heading);
  out.theta_rad = WrapAngle(heading + inc.drot2_rad);
  return out;
}

}  // namespace salsa::sim
