// EkfState: the EKF-SLAM mean X = [x, y, theta, m1x, m1y, ...] and covariance P, with
// the three filter operations of PAPER_NOTES §5 (predict, update, add landmark).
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
  EkfState(const geometry::Pose2& initial_pose, const Eigen::Matrix3d& initial_pose_cov);

  geometry::Pose2 pose() const;
  Eigen::Matrix3d pose_covariance() const { return P_.topLeftCorner<3, 3>(); }
  int landmark_count() const { return static_cast<int>((X_.size() - 3) / 2); }
  Eigen::Vector2d landmark(int index) const { return X_.segment<2>(Offset(index)); }
  Eigen::Matrix2d landmark_covariance(int index) const {
    return P_.block<2, 2>(Offset(index), Offset(index));
  }
  const Eigen::VectorXd& mean() const { return X_; }
  const Eigen::MatrixXd& covariance() const { return P_; }

  // Row of landmark `index` in X (3 + 2 index).
  static int Offset(int index) { return 3 + 2 * index; }

  // What one prediction did, for the smoother.
  struct PredictTerms {
    Eigen::Matrix3d J_f_pose;       // F_x at the prior pose
    Eigen::Matrix3d process_noise;  // F_u Q F_u^T, in state space
  };
  // X <- f(X, u); P_rr <- Fx P_rr Fx^T + Fu Q Fu^T; P_rm <- Fx P_rm. O(n): only the pose
  // rows and columns of P change.
  PredictTerms Predict(const geometry::OdometryIncrement& u, const EkfOptions& options);

  // The innovation of z = (range, bearing) against landmark `index`, before any update.
  struct Innovation {
    Eigen::Vector2d nu;        // z - h(X), bearing wrapped
    Eigen::Matrix2d S;         // H P H^T + R
    double mahalanobis_sq = 0; // nu^T S^-1 nu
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
};

}  // namespace salsa::slam
