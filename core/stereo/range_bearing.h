// Planar range and bearing of a robot-frame point, and their Jacobian.
#pragma once

#include <Eigen/Core>

namespace salsa::stereo {

// (range, bearing) = (hypot(x, y), atan2(y, x)) of p = (x, y) in the robot frame;
// bearing counter-clockwise from +x, so a point to the robot's left is positive.
Eigen::Vector2d RangeBearingOfPoint(const Eigen::Vector2d& p_robot_xy_m);

// J_rb_xy = [[x/r, y/r], [-y/r², x/r²]]. Asserts r > 0.
Eigen::Matrix2d JacobianRangeBearingWrtXy(const Eigen::Vector2d& p_robot_xy_m);

}  // namespace salsa::stereo
