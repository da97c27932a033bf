// EkfState: the EKF-SLAM mean X = [robot, m1x, m1y, ...] and covariance P, with
// the three filter operations of PAPER_NOTES §5 (predict, update, add landmark).
// The robot block is the pose (x, y, theta), optionally followed by the odometry's
// scale error and heading drift (s, h) (EkfOptions::estimate_odometry_bias).
// It knows nothing of descriptors or association: landmarks are state indices.
#pragma once

#include <Eigen/Core>

#include "core/geometry/odometry_increment.h"
#include "core/geometry/pose2.h"
#include "core/slam/ekf_options.h"

namespace salsa::slam {

class EkfState {
 public:
  // Starts with no landmarks. initial_pose_cov must be symmetric PSD (zero is fine).
  // The robot block is the pose alone.
  EkfState(const geometry::Pose2& initial_pose, const Eigen::Matrix3d& initial_pose_cov);
  // With the odometry bias states (s, h), independent of the pose a priori.
  EkfState(const geometry::Pose2& initial_pose, const Eigen::Matrix3d& initial_pose_cov,
           const Eigen::Vector2d& bias_mean, const Eigen::Matrix2d& bias_cov);
  // The robot block of `options`: with bias states (zero mean, the prior sigmas)
  // when options.estimate_odometry_bias.
  static EkfState ForOptions(const geometry::Pose2& initial_pose,
                             const Eigen::Matrix3d& initial_pose_cov, const EkfOptions& options);

  geometry::Pose2 pose() const;
  Eigen::Matrix3d pose_covariance() const { return P_.topLeftCorner<3, 3>(); }
  int landmark_count() const { return static_cast<int>((X_.size() - robot_dim_) / 2); }
  // Rows of the robot block: 3 (pose) or 5 (pose and odometry bias).
  int robot_dim() const { return robot_dim_; }
  bool estimates_odometry_bias() const { return robot_dim_ == 5; }
  // (s, h) and their covariance; zero when not estimated.
  Eigen::Vector2d odometry_bias() const;
  Eigen::Matrix2d odometry_bias_covariance() const;
  Eigen::Vector2d landmark(int index) const { return X_.segment<2>(Offset(index)); }
  Eigen::Matrix2d landmark_covariance(int index) const {
    return P_.block<2, 2>(Offset(index), Offset(index));
  }
  const Eigen::VectorXd& mean() const { return X_; }
  const Eigen::MatrixXd& covariance() const { return P_; }

  // Row of landmark `index` in X (robot_dim + 2 index).
  int Offset(int index) const { return robot_dim_ + 2 * index; }

  // What one prediction did, for the smoother (robot_dim square).
  struct PredictTerms {
    Eigen::MatrixXd J_f_robot;      // F_x: d f / d robot block, at the prior
    Eigen::MatrixXd process_noise;  // F_u Q F_u^T (and the bias random walk), in state space
  };
  // X <- f(X, u); P_rr <- Fx P_rr Fx^T + Fu Q Fu^T; P_rm <- Fx P_rm. O(n): only the robot
  // rows and columns of P change. With bias states, u is the measured increment and f
  // applies CorrectOdometryBias first; (s, h) take a random-walk step.
  PredictTerms Predict(const geometry::OdometryIncrement& u, const EkfOptions& options);

  // The innovation of z = (range, bearing) against landmark `index`, before any update.
  struct Innovation {
    Eigen::Vector2d nu;         // z - h(X), bearing wrapped
    Eigen::Matrix2d S;          // H P H^T + R
    double mahalanobis_sq = 0;  // nu^T S^-1 nu
  };
  // O(1): uses only the pose and landmark blocks of P.
  Innovation Innovate(int index, const Eigen::Vector2d& z, const Eigen::Matrix2d& R) const;

  // EKF update with one range-bearing observation of landmark `index`; returns the
  // innovation it used (its mahalanobis_sq is the NIS). Joseph form, computed without
  // dense n x n products (see ekf_state.cc): O(n^2).
  Innovation Update(int index, const Eigen::Vector2d& z, const Eigen::Matrix2d& R);

  // Appends a landmark at g(pose, z) with the full cross-covariance
  // P_ll = Gx P_rr Gx^T + Gz R Gz^T, P_l* = Gx P_r*. Returns its index. O(n^2)
  // because the matrix is reallocated.
  int AddLandmark(const Eigen::Vector2d& z, const Eigen::Matrix2d& R);

 private:
  Eigen::VectorXd X_;
  Eigen::MatrixXd P_;
  int robot_dim_ = 3;
};

}  // namespace salsa::slam
