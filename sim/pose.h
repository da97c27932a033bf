// The robot's planar pose and odometry increments in Thrun's parameterisation
// (Probabilistic Robotics, 5.4): rotate drot1, translate dtrans, rotate drot2.
// sim keeps its own plain types (harness/pose_convert.h converts them); the
// arithmetic on them, angle wrapping included, is core/geometry's.
#pragma once

namespace salsa::sim {

// Planar pose in the world frame; theta counter-clockwise from +x.
struct Pose2D {
  double x_m = 0.0;        // position x, metres
  double y_m = 0.0;        // position y, metres
  double theta_rad = 0.0;  // heading, radians, counter-clockwise from +x
};

// One odometry increment: rotate by drot1, drive dtrans along the new heading,
// rotate by drot2.
struct OdometryReading {
  double drot1_rad = 0.0;  // first rotation, radians
  double dtrans_m = 0.0;   // translation, metres (>= 0)
  double drot2_rad = 0.0;  // second rotation, radians
};

// The exact increment that takes `from` to `to`: geometry::IncrementBetween
// (a pure rotation below geometry::kPureRotationBelow_m puts the whole turn in
// drot1; rotations wrapped to (-pi, pi] by geometry::WrapAngle).
OdometryReading IncrementBetween(const Pose2D& from, const Pose2D& to);

// Applies an increment to a pose: geometry::ApplyIncrement.
// ApplyIncrement(a, IncrementBetween(a, b)) == b up to rounding (heading wrapped).
Pose2D ApplyIncrement(const Pose2D& pose, const OdometryReading& increment);

}  // namespace salsa::sim
