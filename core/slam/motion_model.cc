#include "core/slam/motion_model.h"

#include <cassert>
#include <cmath>

namespace salsa::slam {

geometry::Pose2 PredictPose(const geometry::Pose2& pose, const geometry::OdometryIncrement& u) {
  return geometry::ApplyIncrement(pose, u);
}

Eigen::Matrix3d MotionJacobianPose(const geometry::Pose2& pose,
                                   const geometry::OdometryIncrement& u) {
  const double a = pose.theta_rad + u.drot1_rad;
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J(0, 2) = -u.dtrans_m * std::sin(a);
  J(1, 2) = u.dtrans_m * std::cos(a);
  return J;
}

Eigen::Matrix3d MotionJacobianControl(const geometry::Pose2& pose,
                                      const geometry::OdometryIncrement& u) {
  const double a = pose.theta_rad + u.drot1_rad;
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d J;
  J << -u.dtrans_m * s, c, 0.0,  //
      u.dtrans_m * c, s, 0.0,    //
      1.0, 0.0, 1.0;
  return J;
}

BiasCorrection CorrectOdometryBias(const geometry::OdometryIncrement& measured, double scale,
                                   double heading_drift_per_m) {
  assert(scale > -1.0 && "a scale error of -100 % or less has no inverse");
  const double inv = 1.0 / (1.0 + scale);
  const double t = measured.dtrans_m * inv;
  BiasCorrection c;
  c.u = {measured.drot1_rad, t, measured.drot2_rad - heading_drift_per_m * t};
  const double dt_ds = -measured.dtrans_m * inv * inv;
  c.du_dbias << 0.0, 0.0,  //
      dt_ds, 0.0,          //
      -heading_drift_per_m * dt_ds, -t;
  c.du_dmeasured << 1.0, 0.0, 0.0,  //
      0.0, inv, 0.0,                //
      0.0, -heading_drift_per_m * inv, 1.0;
  return c;
}

Eigen::Matrix3d ControlNoise(const geometry::OdometryIncrement& u, const EkfOptions& o) {
  const double r1 = u.drot1_rad * u.drot1_rad;
  const double r2 = u.drot2_rad * u.drot2_rad;
  const double t = u.dtrans_m * u.dtrans_m;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  const double a1 = std::abs(u.drot1_rad), a2 = std::abs(u.drot2_rad);
  const double d = std::abs(u.dtrans_m);
  Q(0, 0) = o.alpha1 * r1 + o.alpha2 * t + o.rot_var_per_rad * a1 + o.min_rot_var_rad2;
  Q(1, 1) = o.alpha3 * t + o.alpha4 * (r1 + r2) + o.trans_var_per_m * d + o.min_trans_var_m2;
  Q(2, 2) = o.alpha1 * r2 + o.alpha2 * t + o.rot_var_per_rad * a2 + o.rot_var_per_m * d +
            o.min_rot_var_rad2;
  return Q;
}

}  // namespace salsa::slam
