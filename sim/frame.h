// What the simulated sensors produce, with the ground truth behind it.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/pose.h"

namespace salsa::sim {

// Object-id mask values (StereoFrame::object_ids). Values >= 0 are indices into
// World::features().
inline constexpr int kNone = -1;  // background: no geometry behind the pixel
inline constexpr int kWall =
    -2;  // a geom whose own name, or an ancestor body's, starts with "wall"
inline constexpr int kOther = -3;  // any other geom (furniture, door frames, ...)
inline constexpr int kFloor = -4;  // a plane geom, or a geom / ancestor body named exactly "floor"

// A body named feature_<name>: a salient object (DESIGN.md, scene contract 3).
struct FeatureObject {
  std::string name;       // the body name without the "feature_" prefix
  std::string body_name;  // the full body name, "feature_<name>"
  int body_id = -1;       // MuJoCo body id
  Eigen::Vector3d position_world = Eigen::Vector3d::Zero();  // world xyz of the body frame, metres
};

// A feature object seen in the left image.
struct VisibleObject {
  int feature_index = -1;  // index into World::features()
  int pixel_area = 0;      // left-image pixels whose object_ids is this feature
  cv::Rect bbox_px;        // bounding box of those pixels
  // Fraction of the object inside the image, occlusion ignored: the area of
  // the projected bounding box of its geoms' boxes clipped to the image, over
  // the whole projected area. When part of it is behind the camera: the
  // fraction of those box corners that are in front and inside the image.
  double in_image_fraction = 0.0;
  // Distance along the left optical axis to the body frame, metres.
  double depth_m = 0.0;
};

struct StereoFrame {
  cv::Mat left_bgr;   // CV_8UC3, height_px x width_px, top row first
  cv::Mat right_bgr;  // CV_8UC3, same size, rectified with left (offset along camera x only)
  cv::Mat depth_m;    // CV_32F, left camera z-depth in metres; +inf where object_ids == kNone
  cv::Mat
      object_ids;  // CV_32S, per left pixel: feature index >= 0, or kNone / kWall / kOther / kFloor
  cv::Mat geom_ids;  // CV_32S, per left pixel: the MuJoCo geom id seen there, -1 for none (what
                     // a kOther pixel is: World::GeomName, World::GeomRootBodyName)
  std::vector<VisibleObject> visible;      // features with pixel_area > 0, by feature index
  Eigen::Isometry3d T_world_left_camera;   // OpenCV camera axes: x right, y down, z forward
  Eigen::Isometry3d T_world_right_camera;  // = T_world_left_camera * translation(baseline, 0, 0)
  Pose2D robot_pose;                       // the exact pose the frame was rendered at
};

// One laser scan. "No return" (nothing within max_range_m) is NaN in both
// ranges_m and truth_ranges_m; never a number such as max range.
struct LaserScan {
  std::vector<double> ranges_m;        // noisy ranges, metres (NaN: no return)
  std::vector<double> truth_ranges_m;  // exact ranges along the same beams, metres (NaN: no return)
  std::vector<int> hit_geom_ids;       // MuJoCo geom id hit by each beam, -1 for no return
  double angle_min_rad = 0.0;          // angle of beam 0 in the robot frame, radians
  double angle_increment_rad = 0.0;    // angle between consecutive beams, radians
  double max_range_m = 0.0;            // the configured maximum range, metres
  double height_m = 0.0;               // height of the scan plane, metres
  Pose2D robot_pose;                   // the exact pose the scan was taken at (laser at its origin)

  bool Hit(std::size_t i) const { return hit_geom_ids[i] >= 0; }
  double AngleRad(std::size_t i) const { return angle_min_rad + angle_increment_rad * i; }
};

}  // namespace salsa::sim
