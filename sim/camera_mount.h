// Where the stereo camera sits on the robot. The one definition of the mount:
// World::Load writes the MJCF cameras from it, World::camera_mount() hands it
// to the harness, which builds the core's stereo rig from it.
#pragma once

#include <Eigen/Core>

#include "sim/camera_options.h"

namespace salsa::sim {

// One camera in the robot frame (x forward, y left, z up; the robot body's frame).
struct CameraMount {
  Eigen::Vector3d position_robot_m = Eigen::Vector3d::Zero();  // optical centre, metres
  // The camera's axes as columns in the robot frame, OpenCV's convention
  // (x right, y down, z along the optical axis).
  Eigen::Matrix3d R_robot_camera = Eigen::Matrix3d::Identity();
};

struct StereoMount {
  CameraMount left, right;
  // The right optical centre's offset from the left one along the left
  // camera's x axis, metres (the pair is rectified: same orientation).
  double baseline_m() const;
};

// The robot's pair: both cameras look along robot +x with image x to robot -y
// (right) and image y down, optical centres at height_m above the floor, the
// left at robot y = +baseline_m / 2, the right at -baseline_m / 2.
StereoMount StereoMountOf(const StereoCameraOptions& camera);

}  // namespace salsa::sim
