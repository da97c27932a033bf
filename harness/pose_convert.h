// Conversions between the simulator's and the core's plain pose types (sim never
// includes core, so each has its own).
#pragma once

#include "core/geometry/odometry_increment.h"
#include "core/geometry/pose2.h"
#include "sim/pose.h"

namespace salsa::harness {

inline geometry::Pose2 ToCore(const sim::Pose2D& p) {
  return {p.x_m, p.y_m, p.theta_rad};
}
inline sim::Pose2D ToSim(const geometry::Pose2& p) {
  return {p.x_m, p.y_m, p.theta_rad};
}
inline geometry::OdometryIncrement ToCore(const sim::OdometryReading& u) {
  return {u.drot1_rad, u.dtrans_m, u.drot2_rad};
}

}  // namespace salsa::harness
