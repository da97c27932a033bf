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
Eigen::Matrix3d MotionJacobianPose(const geometry::Pose2& pose,
                                   const geometry::OdometryIncrement& u);

// J_f_u = d f / d (drot1, dtrans, drot2), evaluated at (pose, u).
Eigen::Matrix3d MotionJacobianControl(const geometry::Pose2& pose,
                                      const geometry::OdometryIncrement& u);

// The odometry's systematic errors as the simulator applies them (and as a real
// wheel base shows them): a distance scale error s and a heading drift h per metre
// driven, dtrans_meas = dtrans (1 + s), drot2_meas = drot2 + h dtrans. The corrected
// increment inverts that: dtrans = dtrans_meas / (1 + s), drot2 = drot2_meas - h dtrans.
struct BiasCorrection {
  geometry::OdometryIncrement u;         // the corrected increment
  Eigen::Matrix<double, 3, 2> du_dbias;  // d u / d (s, h)
  Eigen::Matrix3d du_dmeasured;          // d u / d u_meas
};
// scale must be > -1.
BiasCorrection CorrectOdometryBias(const geometry::OdometryIncrement& measured, double scale,
                                   double heading_drift_per_m);

// Q: the diagonal covariance of (drot1, dtrans, drot2): the alpha terms plus the
// rate-independent per-metre and per-radian terms (see EkfOptions).
Eigen::Matrix3d ControlNoise(const geometry::OdometryIncrement& u, const EkfOptions& options);

}  // namespace salsa::slam
