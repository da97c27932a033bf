// The (range, bearing) covariance of a stereo-measured feature point.
#pragma once

#include <Eigen/Core>

#include "core/stereo/stereo_options.h"
#include "core/stereo/stereo_rig.h"

namespace salsa::stereo {

// The map from the left camera's (u, v, d) to the robot-frame (range, bearing):
// (u, v, d) -TriangulatePixel-> p_camera -T_robot_left_camera-> p_robot -(x, y)->
// (range, bearing).
Eigen::Vector2d RangeBearingOfUvd(const StereoRig& rig, const Eigen::Vector3d& uvd);

// J_rb_uvd = J_rb_xy · [I₂ 0] · R_robot_camera · J_point_uvd, at uvd.
Eigen::Matrix<double, 2, 3> JacobianRangeBearingWrtUvd(const StereoRig& rig,
                                                       const Eigen::Vector3d& uvd);

// Covariance of (range, bearing) for a feature whose median point is p_camera_m,
// built from `num_matches` matched points:
//   C_uvd    = diag(σ_px², σ_px², σ_d²)                (u, v, d independent),
//              σ_d² × π/(2n) under kMedianOfMatches (variance of a median of n);
//   C_camera = J_point_uvd · C_uvd · J_point_uvdᵀ, at (u, v, d) = ProjectToUvd(p)
//              (so σ_Z = Z²·σ_d / (fx·B));
//              + spread_weight · π/(2n) · diag(s_X², s_Y², s_Z²), s the robust
//                spread (1.4826 · MAD) of the matched points: the median of
//                keypoints spread over an object is an estimate of its centre;
//   C_xy     = the x-y block of R · C_camera · Rᵀ (R = R_robot_camera);
//   C        = covariance_scale · J_rb_xy · C_xy · J_rb_xyᵀ, then
//              C(0,0) >= range_sigma_floor_m², C(1,1) >= bearing_sigma_floor_rad²
//              (raising a diagonal keeps C symmetric positive definite).
// `spread_camera_m` may be zero. Asserts p_camera_m.z() > 0 and num_matches > 0.
Eigen::Matrix2d RangeBearingCovariance(const StereoRig& rig, const StereoOptions& options,
                                       const Eigen::Vector3d& p_camera_m, int num_matches,
                                       const Eigen::Vector3d& spread_camera_m);

}  // namespace salsa::stereo
