// Trajectories in the TUM RGB-D benchmark format, for evo and other tools:
//   # timestamp tx ty tz qx qy qz qw
//   <t_s> <x_m> <y_m> 0 0 0 <sin(theta/2)> <cos(theta/2)>
// one line per pose; the planar pose lifted to 3-D (z = 0, yaw theta about +z,
// theta wrapped to (-pi, pi] first so qw >= 0). Timestamps "%.6f", every other
// field "%.9f", so a trajectory always gives the same bytes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"

namespace salsa::harness {

struct TimedPose {
  double t_s = 0.0;  // simulated time
  geometry::Pose2 pose;
};

// The file's text, header comment line included.
std::string FormatTumTrajectory(const std::vector<TimedPose>& poses);

// Writes FormatTumTrajectory atomically; throws std::runtime_error naming `path`.
void WriteTumTrajectory(const std::filesystem::path& path, const std::vector<TimedPose>& poses);

}  // namespace salsa::harness
