// TUM trajectory text: one "timestamp tx ty tz qx qy qz qw" line per pose
// (z = 0, yaw as a quaternion about z), fixed precision.
#pragma once

#include <string>
#include <vector>

namespace salsa::harness {

struct TumPose {
  double t_s = 0, x_m = 0, y_m = 0, theta_rad = 0;
};

std::string FormatTum(const std::vector<TumPose>& poses);

}  // namespace salsa::harness
