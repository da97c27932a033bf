// Observation: one salient feature measured by the stereo pair, as the EKF sees it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace salsa::stereo {

struct Observation {
  double range_m = 0.0;      // robot frame, from the robot's origin, in the x-y plane
  double bearing_rad = 0.0;  // robot frame, counter-clockwise from the robot's +x
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // of (range_m, bearing_rad)
  cv::Mat descriptors;  // CV_32F, one 128-float SIFT row per stereo-matched keypoint
  // Robot-frame (x, y) of each row's keypoint, triangulated on its own, in row
  // order (empty: not known). EkfSlam stores them beside the descriptors to tell
  // a view of the whole object from one of a part (SlamOptions::anchor_gate_chi2).
  std::vector<Eigen::Vector2d> row_points_robot_m;
  Eigen::Vector3d point_camera_m =
      Eigen::Vector3d::Zero();  // median point, left camera frame (OpenCV axes)
  int feature_index = -1;       // index of the SalientFeature in the frame's detection
};

}  // namespace salsa::stereo
