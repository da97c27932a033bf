// ScanView: one planar laser scan, as a view on ranges the caller owns.
#pragma once

#include <span>

#include "core/geometry/pose2.h"

namespace salsa::mapping {

// Beam i points at angle_min_rad + i * angle_increment_rad in the laser frame
// (counter-clockwise from the laser's +x).
//
// A "no return" beam (nothing hit within max range) is a range that is NaN,
// +inf, or >= max_range_m: it clears free space out to max_range_m and marks
// no hit. A negative range (or -inf) is invalid and the beam is skipped.
struct ScanView {
  std::span<const double> ranges_m;  // metres; NaN = no return
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double max_range_m = 8.0;
  geometry::Pose2 T_robot_laser;  // the laser's mounting pose in the robot frame
};

}  // namespace salsa::mapping
