// The YAML binding of each options struct: one function per struct, one key per
// field, named exactly as the field (DESIGN.md: a section mirrors its struct).
#pragma once

#include "core/mapping/grid_options.h"
#include "core/saliency/detector_options.h"
#include "core/slam/slam_options.h"
#include "core/stereo/stereo_options.h"
#include "harness/fault_spec.h"
#include "harness/yaml_binder.h"
#include "sim/camera_options.h"
#include "sim/drive_options.h"
#include "sim/laser_options.h"
#include "sim/odometry_options.h"

namespace salsa::harness {

void BindCamera(YamlSection& s, sim::StereoCameraOptions* o);
void BindLaser(YamlSection& s, sim::LaserOptions* o);
void BindOdometry(YamlSection& s, sim::OdometryOptions* o);
void BindDrive(YamlSection& s, sim::DriveOptions* o);
void BindDetector(YamlSection& s, saliency::DetectorOptions* o);
void BindStereo(YamlSection& s, stereo::StereoOptions* o);
void BindSlam(YamlSection& s, slam::SlamOptions* o);
void BindGrid(YamlSection& s, mapping::GridOptions* o);
// The top-level `faults:` list: each item a mapping with `type` and that type's
// keys only (fault_spec.h), every value range-checked; items in file order.
void BindFaults(YamlSection& top, std::vector<Fault>* faults);

}  // namespace salsa::harness
