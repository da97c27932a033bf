#include "core/stereo/triangulation.h"

#include <cassert>

namespace salsa::stereo {

Eigen::Vector3d TriangulatePixel(const StereoRig& rig, const Eigen::Vector3d& uvd) {
  assert(uvd.z() > 0.0);
  const double Z = rig.fx * rig.baseline_m / uvd.z();
  return {(uvd.x() - rig.cx) * Z / rig.fx, (uvd.y() - rig.cy) * Z / rig.fy, Z};
}

Eigen::Matrix3d JacobianPointWrtUvd(const StereoRig& rig, const Eigen::Vector3d& uvd) {
  assert(uvd.z() > 0.0);
  const double Z = rig.fx * rig.baseline_m / uvd.z();
  const double dZ_dd = -Z / uvd.z();  // = -Z² / (fx·B)
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J(0, 0) = Z / rig.fx;
  J(0, 2) = (uvd.x() - rig.cx) / rig.fx * dZ_dd;
  J(1, 1) = Z / rig.fy;
  J(1, 2) = (uvd.y() - rig.cy) / rig.fy * dZ_dd;
  J(2, 2) = dZ_dd;
  return J;
}

Eigen::Vector3d ProjectToUvd(const StereoRig& rig, const Eigen::Vector3d& p) {
  assert(p.z() > 0.0);
  return {rig.fx * p.x() / p.z() + rig.cx, rig.fy * p.y() / p.z() + rig.cy,
          rig.fx * rig.baseline_m / p.z()};
}

}  // namespace salsa::stereo
