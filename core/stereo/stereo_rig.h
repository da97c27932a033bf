// StereoRig: intrinsics, baseline and mounting of a rectified stereo pair.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace salsa::stereo {

// R_robot_camera of a camera looking along the robot's +x, image x to the
// robot's right (-y), image y down (-z).
Eigen::Matrix3d ForwardLookingRotation();

// T_robot_camera of a forward-looking camera at `t_robot_camera_m`.
Eigen::Isometry3d ForwardLookingCamera(const Eigen::Vector3d& t_robot_camera_m);

// Both cameras share the pinhole intrinsics; the right camera is the left one
// shifted by +baseline_m along the left camera's x axis (rectified pair), so a
// point at depth Z has disparity d = u_left - u_right = fx · baseline_m / Z.
// Robot frame: x forward, y left, z up. Camera frame: OpenCV (x right, y down,
// z forward).
struct StereoRig {
  double fx = 500.0;  // focal length along u, pixels
  double fy = 500.0;  // focal length along v, pixels
  double cx = 320.0;  // principal point, pixels
  double cy = 240.0;
  double baseline_m = 0.12;
  // The left camera in the robot frame; by default at the robot origin, looking forward.
  Eigen::Isometry3d T_robot_left_camera = ForwardLookingCamera(Eigen::Vector3d::Zero());

  std::optional<std::string> Validate() const;
};

}  // namespace salsa::stereo
