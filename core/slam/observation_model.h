// The range-bearing observation model of a point landmark and its inverse, with
// Jacobians, in the robot's frame (x forward, bearing counter-clockwise).
#pragma once

#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace salsa::slam {

// z = h(pose, m) = (range_m, bearing_rad), bearing wrapped to (-pi, pi].
// Precondition: the landmark is not at the robot's origin.
Eigen::Vector2d PredictObservation(const geometry::Pose2& pose, const Eigen::Vector2d& landmark_m);

// The two blocks of H: J_h_pose (2x3) and J_h_landmark (2x2).
struct ObservationJacobians {
  Eigen::Matrix<double, 2, 3> J_h_pose;
  Eigen::Matrix2d J_h_landmark;
};
ObservationJacobians ObservationJacobian(const geometry::Pose2& pose,
                                         const Eigen::Vector2d& landmark_m);

// m = g(pose, z) = (x + r cos(theta + b), y + r sin(theta + b)).
Eigen::Vector2d InverseObservation(const geometry::Pose2& pose, const Eigen::Vector2d& z);

// The blocks of the inverse model's Jacobian: J_g_pose (2x3) and J_g_z (2x2).
struct InverseObservationJacobians {
  Eigen::Matrix<double, 2, 3> J_g_pose;
  Eigen::Matrix2d J_g_z;
};
InverseObservationJacobians InverseObservationJacobian(const geometry::Pose2& pose,
                                                       const Eigen::Vector2d& z);

// z - z_predicted with the bearing component wrapped to (-pi, pi].
Eigen::Vector2d Innovation(const Eigen::Vector2d& z, const Eigen::Vector2d& z_predicted);

}  // namespace salsa::slam
