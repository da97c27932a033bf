// Scenario: one scenario file (YAML, DESIGN.md "Scenario files"), validated,
// with every default filled in. The camera, laser, odometry, drive, detector,
// stereo, slam and grid sections mirror their options structs one to one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mapping/grid_options.h"
#include "core/saliency/detector_options.h"
#include "core/slam/slam_options.h"
#include "core/stereo/stereo_options.h"
#include "harness/fault_spec.h"
#include "harness/io/thresholds.h"
#include "harness/overrides.h"
#include "sim/camera_options.h"
#include "sim/drive.h"
#include "sim/drive_options.h"
#include "sim/laser_options.h"
#include "sim/odometry_options.h"
#include "sim/pose.h"

namespace salsa::harness {

struct RobotSpec {
  sim::Pose2D start;      // YAML robot.start: {x_m, y_m, heading_deg}
  double radius_m = 0.2;  // the robot's footprint radius: waypoints and segments keep this clear
};

// Ablation inputs taken from the simulator's ground truth, under names that
// say so (DESIGN.md: the core never sees ground truth otherwise).
struct OracleSpec {
  bool known_association = false;  // the filter is told which object each observation is
  bool perfect_odometry = false;   // the filter and dead reckoning get the exact increments
};

struct Scenario {
  std::filesystem::path file;        // the scenario file as given
  std::string name;                  // the file's stem, e.g. "loop"
  std::string description;           // optional free text
  std::filesystem::path scene_path;  // resolved relative to the scenario file
  std::uint64_t seed = 1;            // every noise stream derives its seed from this

  RobotSpec robot;
  std::vector<sim::Waypoint> path;  // driven in order after the start

  sim::StereoCameraOptions camera;
  sim::LaserOptions laser;
  sim::OdometryOptions odometry;
  sim::DriveOptions drive;
  saliency::DetectorOptions detector;
  stereo::StereoOptions stereo;
  slam::SlamOptions slam;
  mapping::GridOptions grid;

  OracleSpec oracle;
  std::vector<Fault> faults;  // injected between the simulator and the processing, file order

  std::vector<Threshold> thresholds;  // in file order; metrics are known names
};

// Reads, overrides, binds and validates a scenario file. Throws InputError with
// a one-line message naming the file, the key and the value. Does not load the
// scene (see ValidatePathInWorld).
Scenario LoadScenario(const std::filesystem::path& file,
                      const std::vector<Override>& overrides = {});

// The same from YAML text (for tests); `file` names it in messages and anchors
// the scene path.
Scenario ParseScenario(const std::string& yaml_text, const std::filesystem::path& file,
                       const std::vector<Override>& overrides = {});

}  // namespace salsa::harness
