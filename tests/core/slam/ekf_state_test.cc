// EkfState against the textbook dense formulas.
#include "core/slam/ekf_state.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "core/geometry/angles.h"
#include "core/slam/motion_model.h"
#include "core/slam/observation_model.h"

namespace salsa::slam {
namespace {

using geometry::Pose2;

const Eigen::Matrix2d kR = Eigen::Vector2d(0.01, 0.001).asDiagonal();

// A state with a non-trivial covariance and three landmarks.
EkfState MakeState() {
  EkfState s({0.5, -0.2, 0.3}, Eigen::Vector3d(0.01, 0.02, 0.005).asDiagonal());
  const EkfOptions o;
  s.Predict({0.1, 1.0, 0.05}, o);
  s.AddLandmark({2.0, 0.3}, kR);
  s.Predict({-0.2, 0.5, 0.1}, o);
  s.AddLandmark({3.0, -0.8}, kR);
  s.Update(0, {1.4, 0.6}, kR);
  s.AddLandmark({1.5, 2.0}, kR);
  s.Predict({0.3, 0.7, -0.1}, o);
  return s;
}

void ExpectSymmetricPsd(const Eigen::MatrixXd& P) {
  EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(P);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-12);
}

TEST(EkfState, PredictChangesOnlyPoseRowsAndColumns) {
  EkfState s = MakeState();
  const Eigen::MatrixXd P0 = s.covariance();
  const Pose2 prior = s.pose();
  const geometry::OdometryIncrement u{0.2, 0.8, -0.3};
  const EkfOptions o;
  s.Predict(u, o);
  const Eigen::MatrixXd& P = s.covariance();
  const Eigen::Index m = P.cols() - 3;
  const Eigen::Matrix3d F = MotionJacobianPose(prior, u);
  const Eigen::Matrix3d G = MotionJacobianControl(prior, u);
  EXPECT_EQ(P.bottomRightCorner(m, m), P0.bottomRightCorner(m, m));
  EXPECT_LT((P.topRightCorner(3, m) - F * P0.topRightCorner(3, m)).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::Matrix3d Prr =
      F * P0.topLeftCorner<3, 3>() * F.transpose() + G * ControlNoise(u, o) * G.transpose();
  EXPECT_LT((P.topLeftCorner<3, 3>() - Prr).cwiseAbs().maxCoeff(), 1e-14);
  ExpectSymmetricPsd(P);
}

TEST(EkfState, UpdateEqualsDenseJosephForm) {
  EkfState s = MakeState();
  const Eigen::VectorXd X0 = s.mean();
  const Eigen::MatrixXd P0 = s.covariance();
  const int n = static_cast<int>(X0.size());
  const Eigen::Vector2d z{2.1, -0.9};
  const int lm = 1, j = s.Offset(lm);
  const Pose2 pose{X0(0), X0(1), X0(2)};
  const ObservationJacobians J = ObservationJacobian(pose, X0.segment<2>(j));
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, n);
  H.leftCols<3>() = J.J_h_pose;
  H.middleCols<2>(j) = J.J_h_landmark;
  const Eigen::Matrix2d S = H * P0 * H.transpose() + kR;
  const Eigen::MatrixXd K = P0 * H.transpose() * S.inverse();
  const Eigen::Vector2d nu = Innovation(z, PredictObservation(pose, X0.segment<2>(j)));
  const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(n, n) - K * H;
  const Eigen::MatrixXd P_ref = IKH * P0 * IKH.transpose() + K * kR * K.transpose();
  Eigen::VectorXd X_ref = X0 + K * nu;
  X_ref(2) = geometry::WrapAngle(X_ref(2));

  const EkfState::Innovation in = s.Update(lm, z, kR);
  EXPECT_NEAR(in.mahalanobis_sq, nu.dot(S.inverse() * nu), 1e-9);
  EXPECT_LT((s.mean() - X_ref).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((s.covariance() - P_ref).cwiseAbs().maxCoeff(), 1e-12);
  ExpectSymmetricPsd(s.covariance());
  EXPECT_LT(s.covariance().trace(), P0.trace());
}

TEST(EkfState, InnovateMatchesUpdateWithoutChangingState) {
  EkfState s = MakeState();
  const Eigen::MatrixXd P0 = s.covariance();
  const EkfState::Innovation a = s.Innovate(2, {1.0, 1.0}, kR);
  EXPECT_EQ(s.covariance(), P0);
  const EkfState::Innovation b = s.Update(2, {1.0, 1.0}, kR);
  EXPECT_NEAR(a.mahalanobis_sq, b.mahalanobis_sq, 1e-10);
  EXPECT_LT((a.S - b.S).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(EkfState, AddLandmarkUsesFullLinearisedCrossCovariance) {
  EkfState s = MakeState();
  const Eigen::VectorXd X0 = s.mean();
  const Eigen::MatrixXd P0 = s.covariance();
  const int n = static_cast<int>(X0.size());
  const Eigen::Vector2d z{2.5, 2.9};  // bearing near +pi
  const Pose2 pose{X0(0), X0(1), X0(2)};
  const InverseObservationJacobians G = InverseObservationJacobian(pose, z);
  // Augmentation y = [X; g(pose, z)]: J_y_X and J_y_z.
  Eigen::MatrixXd Jx = Eigen::MatrixXd::Zero(n + 2, n);
  Jx.topRows(n).setIdentity();
  Jx.bottomLeftCorner<2, 3>() = G.J_g_pose;
  Eigen::MatrixXd Jz = Eigen::MatrixXd::Zero(n + 2, 2);
  Jz.bottomRows<2>() = G.J_g_z;
  const Eigen::MatrixXd P_ref = Jx * P0 * Jx.transpose() + Jz * kR * Jz.transpose();

  const int index = s.AddLandmark(z, kR);
  EXPECT_EQ(index, 3);
  EXPECT_LT((s.landmark(index) - InverseObservation(pose, z)).norm(), 1e-14);
  EXPECT_LT((s.covariance() - P_ref).cwiseAbs().maxCoeff(), 1e-14);
  ExpectSymmetricPsd(s.covariance());
}

TEST(EkfState, PureRotationPredictKeepsPositionAndGrowsHeadingVariance) {
  EkfState s({1.0, 2.0, 3.0}, Eigen::Matrix3d::Zero());
  s.Predict({0.5, 0.0, 0.0}, EkfOptions{});
  EXPECT_DOUBLE_EQ(s.pose().x_m, 1.0);
  EXPECT_DOUBLE_EQ(s.pose().y_m, 2.0);
  EXPECT_NEAR(s.pose().theta_rad, geometry::WrapAngle(3.5), 1e-12);
  EXPECT_GT(s.pose_covariance()(2, 2), 0.0);
  ExpectSymmetricPsd(s.covariance());
}

}  // namespace
}  // namespace salsa::slam
