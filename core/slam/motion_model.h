// Thrun's odometry motion model for the EKF: the pose prediction, its Jacobians and
// the control-space noise Q (Probabilistic Robotics, §5.4 and Table 5.6).
#pragma once

#include <Eigen/Core>

#include "core/geometry/odometry_increment.h"
#include "core/geometry/pose2.h"
#include "core/slam/ekf_options.h"

namespace salsa::slam {

// f(pose, u): x' = x + dtrans cos(theta + drot1), y' = y + dtrans sin(theta + drot1),
// theta' = wrap(theta + drot1 + drot2). Equal to geometry::ApplyIncrement.
geometry::Pose2 PredictPose(const geometry::Pose2& pose, const geometry::OdometryIncrement& u);

// J_f_pose = d f / d (x, y, theta), evaluated at (pose, u).
Eigen::Matrix3d MotionJacobianPose(const geometry::Pose2& pose, const geometry::OdometryIncrement& u);

// J_f_u = d f / d (drot1, dtrans, drot2), evaluated at (pose, u).
Eigen::Matrix3d MotionJacobianControl(const geometry::Pose2& pose,
                                      const geometry::OdometryIncrement& u);

// Q: the diagonal covariance of (drot1, dtrans, drot2): the alpha terms plus the
// rate-independent per-metre and per-radian terms (see EkfOptions).
Eigen::Matrix3d ControlNoise(const geometry::OdometryIncrement& u, const EkfOptions& options);

}  // namespace salsa::slam
