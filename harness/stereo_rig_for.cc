#include "harness/stereo_rig_for.h"

#include <cassert>

namespace salsa::harness {

stereo::StereoRig RigFor(const sim::CameraIntrinsics& K, const sim::StereoMount& mount) {
  assert(mount.left.R_robot_camera.isApprox(mount.right.R_robot_camera));
  assert((mount.left.position_robot_m + mount.baseline_m() * mount.left.R_robot_camera.col(0))
             .isApprox(mount.right.position_robot_m));
  stereo::StereoRig rig;
  rig.fx = K.fx;
  rig.fy = K.fy;
  rig.cx = K.cx;
  rig.cy = K.cy;
  rig.baseline_m = mount.baseline_m();
  rig.T_robot_left_camera = Eigen::Isometry3d::Identity();
  rig.T_robot_left_camera.linear() = mount.left.R_robot_camera;
  rig.T_robot_left_camera.translation() = mount.left.position_robot_m;
  return rig;
}

stereo::StereoRig RigFor(const sim::World& world) {
  return RigFor(world.intrinsics(), world.camera_mount());
}

}  // namespace salsa::harness
