// Rectified-stereo triangulation: pixel (u, v) and disparity d <-> left-camera point.
#pragma once

#include <Eigen/Core>

#include "core/stereo/stereo_rig.h"

namespace salsa::stereo {

// Z = fx·B/d, X = (u - cx)·Z/fx, Y = (v - cy)·Z/fy, in the left camera frame.
// Asserts d > 0.
Eigen::Vector3d TriangulatePixel(const StereoRig& rig, const Eigen::Vector3d& uvd);

// J_point_uvd = ∂(X, Y, Z)/∂(u, v, d) at uvd. Note ∂Z/∂d = -Z²/(fx·B).
Eigen::Matrix3d JacobianPointWrtUvd(const StereoRig& rig, const Eigen::Vector3d& uvd);

// The inverse of TriangulatePixel: (u, v, d) of a point with Z > 0 (asserted).
Eigen::Vector3d ProjectToUvd(const StereoRig& rig, const Eigen::Vector3d& p_camera_m);

}  // namespace salsa::stereo
