#include "sim/camera_mount.h"

namespace salsa::sim {

double StereoMount::baseline_m() const {
  return (right.position_robot_m - left.position_robot_m).dot(left.R_robot_camera.col(0));
}

StereoMount StereoMountOf(const StereoCameraOptions& camera) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);  // image x: robot right
  R.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);  // image y: down
  R.col(2) = Eigen::Vector3d(1.0, 0.0, 0.0);   // optical axis: robot forward
  const double half_b = 0.5 * camera.baseline_m;
  StereoMount m;
  m.left = {Eigen::Vector3d(0.0, half_b, camera.height_m), R};
  m.right = {Eigen::Vector3d(0.0, -half_b, camera.height_m), R};
  return m;
}

}  // namespace salsa::sim
