#include "core/slam/consistency.h"

#include <Eigen/Cholesky>
#include <limits>

#include "core/geometry/angles.h"

namespace salsa::slam {

double PoseNees(const geometry::Pose2& estimate, const Eigen::Matrix3d& covariance,
                const geometry::Pose2& truth) {
  const Eigen::Vector3d e{estimate.x_m - truth.x_m, estimate.y_m - truth.y_m,
                          geometry::WrapAngle(estimate.theta_rad - truth.theta_rad)};
  const Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return e.dot(llt.solve(e));
}

double Nis(const Eigen::Vector2d& innovation, const Eigen::Matrix2d& S) {
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return innovation.dot(llt.solve(innovation));
}

}  // namespace salsa::slam
