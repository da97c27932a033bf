#include "core/stereo/measurement_covariance.h"

#include <algorithm>
#include <cassert>

#include "core/median.h"
#include "core/stereo/range_bearing.h"
#include "core/stereo/triangulation.h"

namespace salsa::stereo {

Eigen::Vector2d RangeBearingOfUvd(const StereoRig& rig, const Eigen::Vector3d& uvd) {
  const Eigen::Vector3d p_robot = rig.T_robot_left_camera * TriangulatePixel(rig, uvd);
  return RangeBearingOfPoint(p_robot.head<2>());
}

Eigen::Matrix<double, 2, 3> JacobianRangeBearingWrtUvd(const StereoRig& rig,
                                                       const Eigen::Vector3d& uvd) {
  const Eigen::Vector3d p_robot = rig.T_robot_left_camera * TriangulatePixel(rig, uvd);
  const Eigen::Matrix<double, 2, 3> J_xy_camera = rig.T_robot_left_camera.linear().topRows<2>();
  return JacobianRangeBearingWrtXy(p_robot.head<2>()) * J_xy_camera * JacobianPointWrtUvd(rig, uvd);
}

Eigen::Matrix2d RangeBearingCovariance(const StereoRig& rig, const StereoOptions& options,
                                       const Eigen::Vector3d& p_camera_m, int num_matches,
                                       const Eigen::Vector3d& spread_camera_m) {
  assert(p_camera_m.z() > 0.0 && num_matches > 0);
  const Eigen::Vector3d uvd = ProjectToUvd(rig, p_camera_m);
  const double s_px2 = options.pixel_sigma_px * options.pixel_sigma_px;
  const double median_factor = core::MedianVarianceFactor(num_matches);
  double var_d = options.disparity_sigma_px * options.disparity_sigma_px;
  if (options.covariance_model == PointCovarianceModel::kMedianOfMatches) var_d *= median_factor;
  const Eigen::Vector3d var_uvd(s_px2, s_px2, var_d);
  const Eigen::Matrix3d J = JacobianPointWrtUvd(rig, uvd);
  Eigen::Matrix3d C_camera = J * var_uvd.asDiagonal() * J.transpose();
  if (options.spread_weight > 0.0) {
    C_camera += (options.spread_weight * median_factor) *
                spread_camera_m.cwiseAbs2().asDiagonal().toDenseMatrix();
  }
  const Eigen::Matrix3d R = rig.T_robot_left_camera.linear();
  const Eigen::Matrix2d C_xy = (R * C_camera * R.transpose()).topLeftCorner<2, 2>();
  const Eigen::Vector3d p_robot = rig.T_robot_left_camera * p_camera_m;
  const Eigen::Matrix2d J_rb = JacobianRangeBearingWrtXy(p_robot.head<2>());
  Eigen::Matrix2d C = options.covariance_scale * (J_rb * C_xy * J_rb.transpose());
  C(0, 0) = std::max(C(0, 0), options.range_sigma_floor_m * options.range_sigma_floor_m);
  C(1, 1) = std::max(C(1, 1), options.bearing_sigma_floor_rad * options.bearing_sigma_floor_rad);
  return 0.5 * (C + C.transpose());
}

}  // namespace salsa::stereo
