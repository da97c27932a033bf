// Filter consistency measures: NEES of a pose against truth, NIS of an innovation.
#pragma once

#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace salsa::slam {

// NEES = e^T P^-1 e, e = (x - x_true, y - y_true, wrap(theta - theta_true)): 3 dof.
// Returns +inf when P is not positive definite.
double PoseNees(const geometry::Pose2& estimate, const Eigen::Matrix3d& covariance,
                const geometry::Pose2& truth);

// NIS = nu^T S^-1 nu (bearing already wrapped in nu): 2 dof for range-bearing.
double Nis(const Eigen::Vector2d& innovation, const Eigen::Matrix2d& S);

}  // namespace salsa::slam
