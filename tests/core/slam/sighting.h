// A sighting for the association tests: an observation of a world point from the
// filter's current pose, with a fixed range-bearing covariance (5 cm, 1 deg).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>

#include "core/geometry/angles.h"
#include "core/slam/ekf_slam.h"
#include "core/slam/observation_model.h"
#include "synthetic_world.h"

namespace salsa::slam::testing {

inline const Eigen::Matrix2d kSightingR =
    Eigen::Vector2d(0.05 * 0.05, std::pow(geometry::DegToRad(1.0), 2)).asDiagonal();

// z of world point p seen from the filter's current pose, with descriptors d.
inline stereo::Observation See(const EkfSlam& slam, const Eigen::Vector2d& p, const cv::Mat& d) {
  const Eigen::Vector2d z = PredictObservation(slam.pose(), p);
  return MakeObservation(z.x(), z.y(), kSightingR, d);
}

}  // namespace salsa::slam::testing
