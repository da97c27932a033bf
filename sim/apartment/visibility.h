// Which feature objects the robot's camera sees along a path, by ray casting
// against the generated geometry (not by rendering): its centre in the field
// of view of the default camera, in range, seen from the front, large enough,
// and at least three of five points of its face (centre, and 35 % of the way
// to each edge) not occluded by a wall or another object.
#pragma once

#include <vector>

#include "sim/apartment/apartment.h"

namespace salsa::sim::apartment {

inline constexpr double kCameraHeightM = 1.2;  // StereoCameraOptions defaults
inline constexpr double kCameraFovyDeg = 60.0;
inline constexpr double kCameraAspect = 640.0 / 480.0;
inline constexpr double kCameraRateHz = 5.0;
inline constexpr double kCameraBaselineM = 0.12;  // the left camera is 0.06 m to the robot's left
inline constexpr double kMaxViewRangeM = 8.0;
inline constexpr double kMinApparentPx = 16.0;  // projected width at 640 px

// How far off the optical axis (radians, horizontal) object `i` appears to the
// left camera of a robot at `pose`, or a negative number when it is not visible.
double ViewAngle(const Apartment& a, std::size_t i, const Pose2D& pose);

// Frames and best view of every object along the drive from a.start through
// a.path (DriveOptions defaults, camera at kCameraRateHz); sets a->camera_frames.
std::vector<Visibility> VisibilityAlongPath(Apartment* a);

// The start heading from which the most feature objects are in view (72 headings).
double BestStartHeading(const Apartment& a);

}  // namespace salsa::sim::apartment
