// Stereo measurement accuracy: each range-bearing observation against the
// true range and bearing of the object it was on.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"

namespace salsa::harness {

// One observation on a known feature object.
struct StereoSample {
  geometry::Pose2 robot_truth;                               // true robot pose at the frame
  Eigen::Vector2d object_world_m = Eigen::Vector2d::Zero();  // true object (x, y)
  double range_m = 0.0;                                      // measured, robot frame
  double bearing_rad = 0.0;                                  // measured, robot frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // of (range_m, bearing_rad)
};

// With q = robot_truth^-1 * object (the object in the robot frame),
//   e_r = range_m - |q|,  e_b = WrapAngle(bearing_rad - atan2(q.y, q.x)),
// over N samples:
//   stereo_range_mean_error_m          = (1/N) sum e_r            (signed: bias)
//   stereo_range_rmse_m                = sqrt((1/N) sum e_r^2)
//   stereo_range_within_2sigma_frac    = #{|e_r| <= 2 sqrt(cov(0,0))} / N
//   stereo_bearing_mean_error_deg      = deg((1/N) sum e_b)       (signed: bias)
//   stereo_bearing_rmse_deg            = deg(sqrt((1/N) sum e_b^2))
//   stereo_bearing_within_2sigma_frac  = #{|e_b| <= 2 sqrt(cov(1,1))} / N
// Every value is NaN for N = 0.
struct StereoMetrics {
  int observations = 0;
  double stereo_range_mean_error_m = 0.0;
  double stereo_range_rmse_m = 0.0;
  double stereo_range_within_2sigma_frac = 0.0;
  double stereo_bearing_mean_error_deg = 0.0;
  double stereo_bearing_rmse_deg = 0.0;
  double stereo_bearing_within_2sigma_frac = 0.0;
};

StereoMetrics ComputeStereoMetrics(const std::vector<StereoSample>& samples);

// One sample's (e_r, e_b) as above: metres, radians.
Eigen::Vector2d StereoError(const StereoSample& sample);

}  // namespace salsa::harness
