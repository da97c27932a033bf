// Motion, observation and inverse-observation Jacobians against central differences.
#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/slam/ekf_state.h"
#include "core/slam/motion_model.h"
#include "core/slam/observation_model.h"
#include "numeric_jacobian.h"

namespace salsa::slam {
namespace {

using geometry::OdometryIncrement;
using geometry::Pose2;
using testing::NumericJacobian;

Pose2 P(const Eigen::VectorXd& v) {
  return {v(0), v(1), v(2)};
}
Eigen::VectorXd V(const Pose2& p) {
  return Eigen::Vector3d(p.x_m, p.y_m, p.theta_rad);
}

struct Case {
  Pose2 pose;
  OdometryIncrement u;
};
const Case kCases[] = {
    {{0.3, -1.2, 0.4}, {0.2, 0.5, -0.1}},
    {{2.0, 1.0, 3.1}, {0.05, 0.3, 0.04}},    // heading near +pi: wraps during the motion
    {{-1.0, 0.5, -3.05}, {-0.3, 0.0, 0.0}},  // pure rotation across -pi
    {{0.0, 0.0, 1.5}, {3.0, 1.2, -2.9}},
};

TEST(MotionModel, PoseJacobianMatchesNumericDifferentiation) {
  for (const Case& c : kCases) {
    const Eigen::MatrixXd num = NumericJacobian(
        [&](const Eigen::VectorXd& x) { return V(PredictPose(P(x), c.u)); }, V(c.pose), {2});
    EXPECT_LT((MotionJacobianPose(c.pose, c.u) - num).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(MotionModel, ControlJacobianMatchesNumericDifferentiation) {
  for (const Case& c : kCases) {
    const Eigen::MatrixXd num = NumericJacobian(
        [&](const Eigen::VectorXd& u) {
          return V(PredictPose(c.pose, {u(0), u(1), u(2)}));
        },
        Eigen::Vector3d(c.u.drot1_rad, c.u.dtrans_m, c.u.drot2_rad), {2});
    EXPECT_LT((MotionJacobianControl(c.pose, c.u) - num).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(MotionModel, ControlNoiseFollowsThrunAlphas) {
  EkfOptions o{.alpha1 = 0.1,
               .alpha2 = 0.2,
               .alpha3 = 0.3,
               .alpha4 = 0.4,
               .min_rot_var_rad2 = 0.0,
               .min_trans_var_m2 = 0.0,
               .trans_var_per_m = 0.0,
               .rot_var_per_m = 0.0,
               .rot_var_per_rad = 0.0};
  const Eigen::Matrix3d Q = ControlNoise({0.5, 2.0, -0.25}, o);
  EXPECT_NEAR(Q(0, 0), 0.1 * 0.25 + 0.2 * 4.0, 1e-12);
  EXPECT_NEAR(Q(1, 1), 0.3 * 4.0 + 0.4 * (0.25 + 0.0625), 1e-12);
  EXPECT_NEAR(Q(2, 2), 0.1 * 0.0625 + 0.2 * 4.0, 1e-12);
  EXPECT_EQ(Q(0, 1), 0.0);
  // Pure rotation still has rotation noise and (through alpha4) translation noise.
  const Eigen::Matrix3d Qr = ControlNoise({1.0, 0.0, 0.0}, o);
  EXPECT_GT(Qr(0, 0), 0.0);
  EXPECT_GT(Qr(1, 1), 0.0);
}

TEST(MotionModel, ControlNoiseAddsPerMetreAndPerRadianTerms) {
  EkfOptions o{.alpha1 = 0.0,
               .alpha2 = 0.0,
               .alpha3 = 0.0,
               .alpha4 = 0.0,
               .min_rot_var_rad2 = 0.0,
               .min_trans_var_m2 = 0.0,
               .trans_var_per_m = 0.01,
               .rot_var_per_m = 0.002,
               .rot_var_per_rad = 0.003};
  const Eigen::Matrix3d Q = ControlNoise({0.5, 2.0, -0.25}, o);
  EXPECT_NEAR(Q(0, 0), 0.003 * 0.5, 1e-12);
  EXPECT_NEAR(Q(1, 1), 0.01 * 2.0, 1e-12);
  EXPECT_NEAR(Q(2, 2), 0.003 * 0.25 + 0.002 * 2.0, 1e-12);
  EXPECT_EQ(Q(0, 1), 0.0);
}

// The linear terms make the pose covariance of a straight drive independent of the
// odometry rate: 1 m in 10 or in 1000 increments ends with the same covariance, while
// the alpha terms alone shrink by 100x.
TEST(MotionModel, PerMetreNoiseDoesNotDependOnTheIncrementRate) {
  auto drive = [](const EkfOptions& o, int steps) {
    EkfState s({0.0, 0.0, 0.3}, Eigen::Matrix3d::Zero());
    for (int i = 0; i < steps; ++i) s.Predict({0.0, 1.0 / steps, 0.0}, o);
    return Eigen::Matrix3d(s.pose_covariance());
  };
  const EkfOptions linear{.alpha1 = 0.0,
                          .alpha2 = 0.0,
                          .alpha3 = 0.0,
                          .alpha4 = 0.0,
                          .min_rot_var_rad2 = 0.0,
                          .min_trans_var_m2 = 0.0};
  const Eigen::Matrix3d a = drive(linear, 10), b = drive(linear, 1000);
  EXPECT_NEAR(a(2, 2), linear.rot_var_per_m * 1.0, 1e-12);
  // Position: the heading walk's contribution converges (1/3 rot_var_per_m d^3 as the
  // steps shrink); 10 steps are within 15 % of the limit.
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 0.15 * b.cwiseAbs().maxCoeff());
  const EkfOptions thrun{.alpha3 = 0.01,
                         .min_rot_var_rad2 = 0.0,
                         .min_trans_var_m2 = 0.0,
                         .trans_var_per_m = 0.0,
                         .rot_var_per_m = 0.0,
                         .rot_var_per_rad = 0.0};
  EXPECT_NEAR(drive(thrun, 10).trace() / drive(thrun, 1000).trace(), 100.0, 0.1);
}

const std::pair<Pose2, Eigen::Vector2d> kGeometries[] = {
    {{0.0, 0.0, 0.0}, {2.0, 1.0}},
    {{1.0, -1.0, 2.5}, {-3.0, 0.2}},    // landmark behind, bearing near +-pi
    {{-2.0, 0.5, -3.1}, {-4.0, 0.45}},  // heading near -pi, landmark straight ahead
    {{0.5, 0.5, 1.0}, {0.6, 0.4}},      // close range
};

TEST(ObservationModel, JacobiansMatchNumericDifferentiation) {
  for (const auto& geometry : kGeometries) {  // no structured binding: clang 14 cannot capture one
    const Pose2& pose = geometry.first;
    const Eigen::Vector2d& m = geometry.second;
    const ObservationJacobians J = ObservationJacobian(pose, m);
    const Eigen::MatrixXd num_pose = NumericJacobian(
        [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return PredictObservation(P(x), m); },
        V(pose), {1});
    const Eigen::MatrixXd num_lm = NumericJacobian(
        [&](const Eigen::VectorXd& l) -> Eigen::VectorXd { return PredictObservation(pose, l); }, m,
        {1});
    EXPECT_LT((J.J_h_pose - num_pose).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((J.J_h_landmark - num_lm).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(ObservationModel, InverseJacobiansMatchNumericDifferentiation) {
  for (const auto& geometry : kGeometries) {  // no structured binding: clang 14 cannot capture one
    const Pose2& pose = geometry.first;
    const Eigen::Vector2d& m = geometry.second;
    const Eigen::Vector2d z = PredictObservation(pose, m);
    const InverseObservationJacobians G = InverseObservationJacobian(pose, z);
    const Eigen::MatrixXd num_pose = NumericJacobian(
        [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return InverseObservation(P(x), z); },
        V(pose), {});
    const Eigen::MatrixXd num_z = NumericJacobian(
        [&](const Eigen::VectorXd& zz) -> Eigen::VectorXd { return InverseObservation(pose, zz); },
        z, {});
    EXPECT_LT((G.J_g_pose - num_pose).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((G.J_g_z - num_z).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(ObservationModel, InverseUndoesForward) {
  for (const auto& geometry : kGeometries) {  // no structured binding: clang 14 cannot capture one
    const Pose2& pose = geometry.first;
    const Eigen::Vector2d& m = geometry.second;
    EXPECT_LT((InverseObservation(pose, PredictObservation(pose, m)) - m).norm(), 1e-12);
  }
}

TEST(ObservationModel, InnovationWrapsBearingAcrossPi) {
  const Eigen::Vector2d nu =
      Innovation({1.0, geometry::DegToRad(179.0)}, {1.2, geometry::DegToRad(-179.0)});
  EXPECT_NEAR(nu.x(), -0.2, 1e-12);
  EXPECT_NEAR(nu.y(), geometry::DegToRad(-2.0), 1e-12);
}

}  // namespace
}  // namespace salsa::slam
