// The map-conditioned RTS smoother against stochastic cloning: a dense reference EKF
// that copies pose x_c into its state at node c ends with E[x_c | all data] — the
// exact smoothed estimate of the same linearised model.
#include "core/slam/rts_smoother.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <string>

#include "core/slam/ekf_slam.h"
#include "core/slam/motion_model.h"
#include "core/slam/observation_model.h"
#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using geometry::Pose2;
using geometry::WrapAngle;

// Dense EKF over [pose, (odometry bias), landmarks and clones in the order added].
class DenseReference {
 public:
  DenseReference(const Pose2& p, const EkfOptions& o) : r_(o.estimate_odometry_bias ? 5 : 3) {
    X_ = Eigen::VectorXd::Zero(r_);
    X_.head<3>() << p.x_m, p.y_m, p.theta_rad;
    P_ = Eigen::MatrixXd::Zero(r_, r_);
    if (r_ == 5) {
      P_(3, 3) = o.scale_bias_prior_sigma * o.scale_bias_prior_sigma;
      P_(4, 4) = o.heading_bias_prior_sigma_rad_per_m * o.heading_bias_prior_sigma_rad_per_m;
    }
  }

  Pose2 pose() const { return {X_(0), X_(1), X_(2)}; }

  void Predict(const geometry::OdometryIncrement& measured, const EkfOptions& o) {
    const Pose2 prior = pose();
    const Eigen::Index n = X_.size();
    geometry::OdometryIncrement u = measured;
    Eigen::MatrixXd F = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
    Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
    if (r_ == 5) {
      const BiasCorrection c = CorrectOdometryBias(measured, X_(3), X_(4));
      u = c.u;
      G = c.du_dmeasured;
      F.block<3, 2>(0, 3) = MotionJacobianControl(prior, u) * c.du_dbias;
      Q(3, 3) = o.scale_bias_var_per_m * std::abs(u.dtrans_m);
      Q(4, 4) = o.heading_bias_var_per_m * std::abs(u.dtrans_m);
    }
    F.topLeftCorner<3, 3>() = MotionJacobianPose(prior, u);
    G = MotionJacobianControl(prior, u) * G;
    Q.topLeftCorner<3, 3>() = G * ControlNoise(u, o) * G.transpose();
    P_ = F * P_ * F.transpose() + Q;
    const Pose2 next = PredictPose(prior, u);
    X_.head<3>() << next.x_m, next.y_m, next.theta_rad;
  }

  void Update(int landmark, const Eigen::Vector2d& z, const Eigen::Matrix2d& R) {
    const Eigen::Index n = X_.size(), j = landmark_offset_.at(landmark);
    const ObservationJacobians J = ObservationJacobian(pose(), X_.segment<2>(j));
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, n);
    H.leftCols<3>() = J.J_h_pose;
    H.middleCols<2>(j) = J.J_h_landmark;
    const Eigen::Matrix2d S = H * P_ * H.transpose() + R;
    const Eigen::MatrixXd K = P_ * H.transpose() * S.inverse();
    X_ += K * Innovation(z, PredictObservation(pose(), X_.segment<2>(j)));
    X_(2) = WrapAngle(X_(2));
    const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(n, n) - K * H;
    P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  }

  void AddLandmark(const Eigen::Vector2d& z, const Eigen::Matrix2d& R) {
    const InverseObservationJacobians G = InverseObservationJacobian(pose(), z);
    const Eigen::Index n = X_.size();
    Eigen::MatrixXd Jx = Eigen::MatrixXd::Zero(n + 2, n), Jz = Eigen::MatrixXd::Zero(n + 2, 2);
    Jx.topRows(n).setIdentity();
    Jx.bottomLeftCorner<2, 3>() = G.J_g_pose;
    Jz.bottomRows<2>() = G.J_g_z;
    P_ = Jx * P_ * Jx.transpose() + Jz * R * Jz.transpose();
    X_.conservativeResize(n + 2);
    X_.tail<2>() = InverseObservation(pose(), z);
    landmark_offset_.push_back(n);
  }

  // Appends a copy of the current pose; returns its offset.
  Eigen::Index ClonePose() {
    const Eigen::Index n = X_.size();
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n + 3, n);
    J.topRows(n).setIdentity();
    J.bottomLeftCorner<3, 3>().setIdentity();
    P_ = J * P_ * J.transpose();
    X_.conservativeResize(n + 3);
    X_.tail<3>() = X_.head<3>();
    return n;
  }

  const Eigen::VectorXd& mean() const { return X_; }
  const Eigen::MatrixXd& cov() const { return P_; }

 private:
  int r_;
  Eigen::VectorXd X_;
  Eigen::MatrixXd P_;
  std::vector<Eigen::Index> landmark_offset_;
};

// Drives a 2 m circle observing a ring of landmarks every `update_every` steps and
// compares smoothed nodes with the clones' final estimates.
void ExpectSmootherMatchesCloning(int update_every, bool estimate_bias) {
  sim::GaussianStream world_rng(7), odo_rng(8), sensor_rng(9);
  testing::SyntheticWorld world = testing::RingWorld(10, 4.0, world_rng);
  world.half_fov_rad = geometry::DegToRad(50.0);
  world.max_range_m = 5.0;
  SlamOptions options;
  options.ekf = {.alpha1 = 0.02, .alpha2 = 0.002, .alpha3 = 0.01, .alpha4 = 0.0005};
  options.ekf.estimate_odometry_bias = estimate_bias;
  const Pose2 start{2.0, 0.0, geometry::kPi / 2};
  EkfSlam slam(options, start);
  DenseReference ref(start, options.ekf);
  const std::vector<int> clone_nodes{3, 20, 45};
  std::vector<Eigen::Index> clone_offsets;

  auto observe = [&](const Pose2& truth) {
    std::vector<int> ids;
    const auto obs = world.Observe(truth, sensor_rng, &ids);
    std::vector<std::string> keys;
    for (int i : ids) keys.push_back(std::to_string(i));
    const UpdateSummary s = slam.UpdateWithKnownAssociation(obs, keys);
    for (size_t i = 0; i < obs.size(); ++i) {  // the reference in EkfSlam's order
      if (s.outcomes[i].decision == AssociationDecision::kAssociated) {
        ref.Update(s.outcomes[i].landmark_id, MeasurementOf(obs[i]), obs[i].covariance);
      }
    }
    for (size_t i = 0; i < obs.size(); ++i) {
      if (s.outcomes[i].decision == AssociationDecision::kNewLandmark) {
        ref.AddLandmark(MeasurementOf(obs[i]), obs[i].covariance);
      }
    }
  };

  Pose2 truth = start;
  const auto increments = testing::CircleIncrements(2.0, 50);
  for (size_t k = 0; k <= increments.size(); ++k) {
    if (k > 0) {
      truth = geometry::ApplyIncrement(truth, increments[k - 1]);
      const auto u = testing::NoisyOdometry(increments[k - 1], options.ekf, odo_rng);
      slam.Predict(u);
      ref.Predict(u, options.ekf);
    }
    if (k % update_every == 0) observe(truth);
    if (std::find(clone_nodes.begin(), clone_nodes.end(), static_cast<int>(k)) !=
        clone_nodes.end()) {
      clone_offsets.push_back(ref.ClonePose());
    }
  }
  ASSERT_GT(slam.landmark_count(), 5);
  // The reference agrees with EkfSlam on the pose.
  const int r = estimate_bias ? 5 : 3;
  ASSERT_EQ(slam.state().robot_dim(), r);
  EXPECT_LT((ref.mean().head(r) - slam.state().mean().head(r)).cwiseAbs().maxCoeff(), 1e-9);

  const PoseTrack smoothed = slam.Smooth();
  ASSERT_EQ(smoothed.poses.size(), increments.size() + 1);
  for (size_t c = 0; c < clone_nodes.size(); ++c) {
    const Eigen::Index o = clone_offsets[c];
    const Pose2& p = smoothed.poses[clone_nodes[c]];
    const Eigen::Vector3d d{p.x_m - ref.mean()(o), p.y_m - ref.mean()(o + 1),
                            WrapAngle(p.theta_rad - ref.mean()(o + 2))};
    EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-8) << "node " << clone_nodes[c];
    EXPECT_LT(
        (smoothed.covariances[clone_nodes[c]] - ref.cov().block<3, 3>(o, o)).cwiseAbs().maxCoeff(),
        1e-10)
        << "node " << clone_nodes[c];
  }
}

TEST(RtsSmoother, MapConditionedMatchesStochasticCloning) {
  ExpectSmootherMatchesCloning(1, false);
}

// Nodes after predictions alone take the O(n) propagation path.
TEST(RtsSmoother, MapConditionedMatchesCloningWithUpdatesEveryThirdStep) {
  ExpectSmootherMatchesCloning(3, false);
}

// With the odometry bias in the robot block: the smoother runs on the 5-state chain.
TEST(RtsSmoother, WithOdometryBiasStatesMatchesStochasticCloning) {
  ExpectSmootherMatchesCloning(1, true);
  ExpectSmootherMatchesCloning(3, true);
}

// Predictions before the first landmark (an empty map: no regression to propagate),
// then a landmark: every smoother history keeps one pose per node, and with no
// measurement of the early poses smoothing leaves them at the odometry chain.
TEST(RtsSmoother, PredictionsBeforeAnyLandmarkAreSmoothed) {
  for (SmootherHistory h : {SmootherHistory::kMapConditioned, SmootherHistory::kPoseMarginal}) {
    SlamOptions o;
    o.smoother_history = h;
    EkfSlam slam(o, Pose2{0.0, 0.0, 0.0});
    for (int k = 0; k < 3; ++k) {
      slam.Predict({0.0, 0.1, 0.0});
      slam.Update({});
    }
    sim::GaussianStream rng(7);
    const stereo::Observation obs = testing::MakeObservation(
        2.0, 0.1, Eigen::Vector2d(1e-4, 1e-4).asDiagonal(), testing::RandomDescriptors(8, rng));
    slam.Update(std::vector<stereo::Observation>{obs});
    slam.Predict({0.0, 0.1, 0.0});
    const PoseTrack t = slam.Smooth();
    ASSERT_EQ(t.poses.size(), 5u);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(t.poses[k].x_m, 0.1 * k, 1e-9) << k;
  }
}

}  // namespace
}  // namespace salsa::slam
