#include "core/slam/observation_model.h"

#include <cassert>
#include <cmath>

#include "core/geometry/angles.h"

namespace salsa::slam {

using geometry::WrapAngle;

Eigen::Vector2d PredictObservation(const geometry::Pose2& pose, const Eigen::Vector2d& m) {
  const double dx = m.x() - pose.x_m, dy = m.y() - pose.y_m;
  return {std::hypot(dx, dy), WrapAngle(std::atan2(dy, dx) - pose.theta_rad)};
}

ObservationJacobians ObservationJacobian(const geometry::Pose2& pose, const Eigen::Vector2d& m) {
  const double dx = m.x() - pose.x_m, dy = m.y() - pose.y_m;
  const double q = dx * dx + dy * dy;
  assert(q > 0.0 && "landmark at the robot's origin");
  const double r = std::sqrt(q);
  ObservationJacobians J;
  J.J_h_pose << -dx / r, -dy / r, 0.0,  //
      dy / q, -dx / q, -1.0;
  J.J_h_landmark << dx / r, dy / r,  //
      -dy / q, dx / q;
  return J;
}

Eigen::Vector2d InverseObservation(const geometry::Pose2& pose, const Eigen::Vector2d& z) {
  const double a = pose.theta_rad + z.y();
  return {pose.x_m + z.x() * std::cos(a), pose.y_m + z.x() * std::sin(a)};
}

InverseObservationJacobians InverseObservationJacobian(const geometry::Pose2& pose,
                                                       const Eigen::Vector2d& z) {
  const double a = pose.theta_rad + z.y();
  const double c = std::cos(a), s = std::sin(a), r = z.x();
  InverseObservationJacobians J;
  J.J_g_pose << 1.0, 0.0, -r * s,  //
      0.0, 1.0, r * c;
  J.J_g_z << c, -r * s,  //
      s, r * c;
  return J;
}

Eigen::Vector2d Innovation(const Eigen::Vector2d& z, const Eigen::Vector2d& z_predicted) {
  return {z.x() - z_predicted.x(), WrapAngle(z.y() - z_predicted.y())};
}

}  // namespace salsa::slam
