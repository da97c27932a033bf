#include "core/stereo/stereo_rig.h"

#include <cmath>

namespace salsa::stereo {

std::optional<std::string> StereoRig::Validate() const {
  if (!(std::isfinite(fx) && fx > 0.0)) return "fx must be > 0";
  if (!(std::isfinite(fy) && fy > 0.0)) return "fy must be > 0";
  if (!std::isfinite(cx)) return "cx must be finite";
  if (!std::isfinite(cy)) return "cy must be finite";
  if (!(std::isfinite(baseline_m) && baseline_m > 0.0)) return "baseline_m must be > 0";
  const Eigen::Matrix3d R = T_robot_left_camera.linear();
  if (!R.allFinite() || !(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0.0)
    return "T_robot_left_camera must be a rigid transform";
  return std::nullopt;
}

Eigen::Matrix3d ForwardLookingRotation() {
  Eigen::Matrix3d R;
  // Columns: the camera's x, y, z axes in the robot frame.
  R.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  R.col(2) = Eigen::Vector3d(1.0, 0.0, 0.0);
  return R;
}

Eigen::Isometry3d ForwardLookingCamera(const Eigen::Vector3d& t_robot_camera_m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = ForwardLookingRotation();
  T.translation() = t_robot_camera_m;
  return T;
}

}  // namespace salsa::stereo
