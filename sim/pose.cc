#include "sim/pose.h"

#include "core/geometry/odometry_increment.h"

namespace salsa::sim {
namespace {

geometry::Pose2 ToGeometry(const Pose2D& p) {
  return {p.x_m, p.y_m, p.theta_rad};
}

}  // namespace

OdometryReading IncrementBetween(const Pose2D& from, const Pose2D& to) {
  const geometry::OdometryIncrement u =
      geometry::IncrementBetween(ToGeometry(from), ToGeometry(to));
  return {u.drot1_rad, u.dtrans_m, u.drot2_rad};
}

Pose2D ApplyIncrement(const Pose2D& pose, const OdometryReading& inc) {
  const geometry::Pose2 p =
      geometry::ApplyIncrement(ToGeometry(pose), {inc.drot1_rad, inc.dtrans_m, inc.drot2_rad});
  return {p.x_m, p.y_m, p.theta_rad};
}

}  // namespace salsa::sim
