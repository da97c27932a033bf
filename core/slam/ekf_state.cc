#include "core/slam/ekf_state.h"

#include <algorithm>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cassert>

#include "core/geometry/angles.h"
#include "core/slam/motion_model.h"
#include "core/slam/observation_model.h"

namespace salsa::slam {
namespace {

constexpr double kMaxScaleBias = 0.5;
constexpr double kMaxHeadingBiasRadPerM = 1.0;

}  // namespace

using geometry::Pose2;

namespace {

void MirrorLowerToUpper(Eigen::MatrixXd& P) {
  for (Eigen::Index c = 1; c < P.cols(); ++c) {
    for (Eigen::Index r = 0; r < c; ++r) P(r, c) = P(c, r);
  }
}

}  // namespace

EkfState::EkfState(const Pose2& initial_pose, const Eigen::Matrix3d& initial_pose_cov)
    : X_(3), P_(initial_pose_cov) {
  X_ << initial_pose.x_m, initial_pose.y_m, geometry::WrapAngle(initial_pose.theta_rad);
  assert(initial_pose_cov.isApprox(initial_pose_cov.transpose()) || initial_pose_cov.isZero());
}

EkfState::EkfState(const Pose2& initial_pose, const Eigen::Matrix3d& initial_pose_cov,
                   const Eigen::Vector2d& bias_mean, const Eigen::Matrix2d& bias_cov)
    : X_(5), P_(Eigen::MatrixXd::Zero(5, 5)), robot_dim_(5) {
  X_ << initial_pose.x_m, initial_pose.y_m, geometry::WrapAngle(initial_pose.theta_rad), bias_mean;
  P_.topLeftCorner<3, 3>() = initial_pose_cov;
  P_.bottomRightCorner<2, 2>() = bias_cov;
  assert(bias_mean(0) > -1.0);
}

EkfState EkfState::ForOptions(const Pose2& initial_pose, const Eigen::Matrix3d& initial_pose_cov,
                              const EkfOptions& options) {
  if (!options.estimate_odometry_bias) return EkfState(initial_pose, initial_pose_cov);
  const Eigen::Vector2d sigma(options.scale_bias_prior_sigma,
                              options.heading_bias_prior_sigma_rad_per_m);
  return EkfState(initial_pose, initial_pose_cov, Eigen::Vector2d::Zero(),
                  sigma.cwiseAbs2().asDiagonal());
}

Pose2 EkfState::pose() const {
  return {X_(0), X_(1), X_(2)};
}

Eigen::Vector2d EkfState::odometry_bias() const {
  return estimates_odometry_bias() ? Eigen::Vector2d(X_.segment<2>(3)) : Eigen::Vector2d::Zero();
}

Eigen::Matrix2d EkfState::odometry_bias_covariance() const {
  return estimates_odometry_bias() ? Eigen::Matrix2d(P_.block<2, 2>(3, 3))
                                   : Eigen::Matrix2d::Zero();
}

EkfState::PredictTerms EkfState::Predict(const geometry::OdometryIncrement& u_measured,
                                         const EkfOptions& options) {
  const Pose2 prior = pose();
  const int r = robot_dim_;
  geometry::OdometryIncrement u = u_measured;
  Eigen::Matrix3d du_dmeasured = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, 2> du_dbias = Eigen::Matrix<double, 3, 2>::Zero();
  if (estimates_odometry_bias()) {
    const BiasCorrection c = CorrectOdometryBias(u_measured, X_(3), X_(4));
    u = c.u;
    du_dmeasured = c.du_dmeasured;
    du_dbias = c.du_dbias;
  }
  const Eigen::Matrix3d Fu = MotionJacobianControl(prior, u);
  const Eigen::Matrix3d G = Fu * du_dmeasured;
  PredictTerms t;
  t.J_f_robot = Eigen::MatrixXd::Identity(r, r);
  t.J_f_robot.topLeftCorner<3, 3>() = MotionJacobianPose(prior, u);
  t.process_noise = Eigen::MatrixXd::Zero(r, r);
  t.process_noise.topLeftCorner<3, 3>() = G * ControlNoise(u, options) * G.transpose();
  if (estimates_odometry_bias()) {
    t.J_f_robot.topRightCorner<3, 2>() = Fu * du_dbias;
    const double d = std::abs(u.dtrans_m);
    t.process_noise(3, 3) = options.scale_bias_var_per_m * d;
    t.process_noise(4, 4) = options.heading_bias_var_per_m * d;
  }

  const Pose2 next = PredictPose(prior, u);
  X_.head<3>() << next.x_m, next.y_m, next.theta_rad;

  const Eigen::MatrixXd& F = t.J_f_robot;
  const Eigen::MatrixXd Prr = F * P_.topLeftCorner(r, r) * F.transpose() + t.process_noise;
  P_.topLeftCorner(r, r) = 0.5 * (Prr + Prr.transpose());
  const Eigen::Index m = P_.cols() - r;
  if (m > 0) {
    const Eigen::MatrixXd Prm = F * P_.topRightCorner(r, m);
    P_.topRightCorner(r, m) = Prm;
    P_.bottomLeftCorner(m, r) = Prm.transpose();
  }
  return t;
}

EkfState::Innovation EkfState::Innovate(int index, const Eigen::Vector2d& z,
                                        const Eigen::Matrix2d& R) const {
  assert(index >= 0 && index < landmark_count());
  const int j = Offset(index);
  const Pose2 p = pose();
  const Eigen::Vector2d m = X_.segment<2>(j);
  const ObservationJacobians J = ObservationJacobian(p, m);
  const Eigen::Matrix<double, 2, 3>& Hp = J.J_h_pose;
  const Eigen::Matrix2d& Hl = J.J_h_landmark;
  const Eigen::Matrix<double, 2, 2> cross = Hp * P_.block<3, 2>(0, j) * Hl.transpose();
  Innovation in;
  in.S = Hp * P_.topLeftCorner<3, 3>() * Hp.transpose() + cross + cross.transpose() +
         Hl * P_.block<2, 2>(j, j) * Hl.transpose() + R;
  in.S = 0.5 * (in.S + in.S.transpose());
  in.nu = slam::Innovation(z, PredictObservation(p, m));
  in.mahalanobis_sq = in.nu.dot(in.S.ldlt().solve(in.nu));
  return in;
}

// Joseph form without n x n products. With M = P H^T (n x 2, from the two non-zero
// blocks of H) and P symmetric, H P = M^T and H P H^T = H M, so
//   (I - K H) P (I - K H)^T + K R K^T = P - K M^T - M K^T + K S K^T
// for any gain K (not only the optimal one, which is what makes Joseph robust).
// With W = K S / 2 - M this is P + W K^T + K W^T: one symmetric rank-4 update.
EkfState::Innovation EkfState::Update(int index, const Eigen::Vector2d& z,
                                      const Eigen::Matrix2d& R) {
  assert(index >= 0 && index < landmark_count());
  const int j = Offset(index);
  const Pose2 p = pose();
  const ObservationJacobians J = ObservationJacobian(p, X_.segment<2>(j));
  const Eigen::Matrix<double, 2, 3>& Hp = J.J_h_pose;
  const Eigen::Matrix2d& Hl = J.J_h_landmark;

  const Eigen::MatrixXd M =
      P_.leftCols<3>() * Hp.transpose() + P_.middleCols<2>(j) * Hl.transpose();
  Innovation in;
  in.S = Hp * M.topRows<3>() + Hl * M.middleRows<2>(j) + R;
  in.S = 0.5 * (in.S + in.S.transpose());
  in.nu = slam::Innovation(z, PredictObservation(p, X_.segment<2>(j)));
  const Eigen::Matrix2d S_inv = in.S.inverse();
  in.mahalanobis_sq = in.nu.dot(S_inv * in.nu);

  const Eigen::MatrixXd K = M * S_inv;
  X_.noalias() += K * in.nu;
  X_(2) = geometry::WrapAngle(X_(2));
  if (estimates_odometry_bias()) {
    // The biases' physical range (an odometry that reads 1.5x or 0.5x the
    // distance; 1 rad of drift per metre): an update beyond it, possible only
    // with process noise far above any odometry's, is projected back onto it,
    // so the scale correction 1 / (1 + s) stays defined.
    X_(3) = std::clamp(X_(3), -kMaxScaleBias, kMaxScaleBias);
    X_(4) = std::clamp(X_(4), -kMaxHeadingBiasRadPerM, kMaxHeadingBiasRadPerM);
  }

  const Eigen::MatrixXd W = 0.5 * K * in.S - M;
  for (int c = 0; c < 2; ++c) P_.selfadjointView<Eigen::Lower>().rankUpdate(W.col(c), K.col(c));
  MirrorLowerToUpper(P_);
  return in;
}

int EkfState::AddLandmark(const Eigen::Vector2d& z, const Eigen::Matrix2d& R) {
  const Pose2 p = pose();
  const InverseObservationJacobians G = InverseObservationJacobian(p, z);
  const Eigen::Index n = X_.size();
  const Eigen::MatrixXd Plx = G.J_g_pose * P_.topRows<3>();  // 2 x n: cross with everything
  Eigen::Matrix2d Pll = G.J_g_pose * P_.topLeftCorner<3, 3>() * G.J_g_pose.transpose() +
                        G.J_g_z * R * G.J_g_z.transpose();
  Pll = 0.5 * (Pll + Pll.transpose());

  X_.conservativeResize(n + 2);
  X_.tail<2>() = InverseObservation(p, z);
  P_.conservativeResize(n + 2, n + 2);
  P_.bottomLeftCorner(2, n) = Plx;
  P_.topRightCorner(n, 2) = Plx.transpose();
  P_.bottomRightCorner<2, 2>() = Pll;
  return landmark_count() - 1;
}

}  // namespace salsa::slam
