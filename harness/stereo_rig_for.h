// The core's stereo rig for the simulator's camera: its intrinsics and the
// mount the simulator built the cameras from (sim/camera_mount.h), so the
// measurer triangulates from where the images were rendered.
#pragma once

#include "core/stereo/stereo_rig.h"
#include "sim/camera_mount.h"
#include "sim/camera_options.h"
#include "sim/world.h"

namespace salsa::harness {

// fx, fy, cx, cy from `intrinsics`; T_robot_left_camera the left camera's
// mount; baseline_m the mount's. The mount is a rectified pair (asserted).
stereo::StereoRig RigFor(const sim::CameraIntrinsics& intrinsics, const sim::StereoMount& mount);

// RigFor(world.intrinsics(), world.camera_mount()).
stereo::StereoRig RigFor(const sim::World& world);

}  // namespace salsa::harness
