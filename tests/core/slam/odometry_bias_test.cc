// The odometry bias states (EkfOptions::estimate_odometry_bias): the correction,
// its Jacobians, the augmented prediction, and that the filter learns the bias.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/geometry/angles.h"
#include "core/slam/ekf_slam.h"
#include "core/slam/ekf_state.h"
#include "core/slam/motion_model.h"
#include "numeric_jacobian.h"
#include "sim/random.h"
#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using geometry::OdometryIncrement;
using geometry::Pose2;
using testing::NumericJacobian;

Eigen::Vector3d V(const OdometryIncrement& u) {
  return {u.drot1_rad, u.dtrans_m, u.drot2_rad};
}
OdometryIncrement U(const Eigen::VectorXd& v) {
  return {v(0), v(1), v(2)};
}

// The simulator's systematic errors (sim/odometry_options.h) written out.
OdometryIncrement Biased(const OdometryIncrement& u, double scale, double drift) {
  return {u.drot1_rad, u.dtrans_m * (1.0 + scale), u.drot2_rad + drift * u.dtrans_m};
}

TEST(OdometryBias, CorrectionUndoesTheSimulatorsSystematicErrors) {
  const OdometryIncrement truth{0.2, 0.7, -0.1};
  const BiasCorrection c = CorrectOdometryBias(Biased(truth, 0.03, -0.02), 0.03, -0.02);
  EXPECT_NEAR(c.u.drot1_rad, truth.drot1_rad, 1e-12);
  EXPECT_NEAR(c.u.dtrans_m, truth.dtrans_m, 1e-12);
  EXPECT_NEAR(c.u.drot2_rad, truth.drot2_rad, 1e-12);
}

TEST(OdometryBias, CorrectionJacobiansMatchNumericDifferentiation) {
  const OdometryIncrement um{0.3, 0.9, -0.2};
  const double s = 0.04, h = 0.015;
  const BiasCorrection c = CorrectOdometryBias(um, s, h);
  const Eigen::MatrixXd Jb = NumericJacobian(
      [&](const Eigen::VectorXd& b) -> Eigen::VectorXd {
        return V(CorrectOdometryBias(um, b(0), b(1)).u);
      },
      Eigen::Vector2d(s, h), {});
  const Eigen::MatrixXd Jm = NumericJacobian(
      [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
        return V(CorrectOdometryBias(U(v), s, h).u);
      },
      V(um), {});
  EXPECT_LT((Jb - c.du_dbias).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((Jm - c.du_dmeasured).cwiseAbs().maxCoeff(), 1e-8);
}

// The robot block after one Predict, as a function of the robot block before it.
Eigen::VectorXd PredictRobot(const Eigen::VectorXd& robot, const OdometryIncrement& u,
                             const EkfOptions& o) {
  EkfState s({robot(0), robot(1), robot(2)}, Eigen::Matrix3d::Zero(), robot.tail<2>(),
             Eigen::Matrix2d::Zero());
  s.Predict(u, o);
  return s.mean().head<5>();
}

TEST(OdometryBias, AugmentedPredictJacobianMatchesNumericDifferentiation) {
  EkfOptions o;
  o.estimate_odometry_bias = true;
  const OdometryIncrement u{0.25, 0.8, -0.15};
  Eigen::VectorXd x0(5);
  x0 << 0.4, -1.0, 3.0, 0.03, -0.012;  // heading near pi: the prediction wraps
  EkfState s({x0(0), x0(1), x0(2)}, Eigen::Matrix3d::Zero(), x0.tail<2>(), Eigen::Matrix2d::Zero());
  const EkfState::PredictTerms t = s.Predict(u, o);
  const Eigen::MatrixXd J =
      NumericJacobian([&](const Eigen::VectorXd& x) { return PredictRobot(x, u, o); }, x0, {2});
  ASSERT_EQ(t.J_f_robot.rows(), 5);
  EXPECT_LT((J - t.J_f_robot).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(OdometryBias, PredictPropagatesTheFullRobotBlockAndLeavesTheMapAlone) {
  EkfOptions o;
  o.estimate_odometry_bias = true;
  const Eigen::Matrix2d R = Eigen::Vector2d(0.01, 0.001).asDiagonal();
  EkfState s =
      EkfState::ForOptions({0.5, -0.2, 0.3}, Eigen::Vector3d(0.01, 0.02, 0.005).asDiagonal(), o);
  ASSERT_EQ(s.robot_dim(), 5);
  s.Predict({0.1, 1.0, 0.05}, o);
  s.AddLandmark({2.0, 0.3}, R);
  s.Update(0, {1.9, 0.35}, R);
  s.AddLandmark({3.0, -0.8}, R);
  const Eigen::MatrixXd P0 = s.covariance();
  const OdometryIncrement u{0.2, 0.8, -0.3};
  const EkfState::PredictTerms t = s.Predict(u, o);
  const Eigen::MatrixXd& P = s.covariance();
  const Eigen::Index m = P.cols() - 5;
  const Eigen::MatrixXd& F = t.J_f_robot;
  EXPECT_EQ(P.bottomRightCorner(m, m), P0.bottomRightCorner(m, m));
  EXPECT_LT((P.topRightCorner(5, m) - F * P0.topRightCorner(5, m)).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::MatrixXd Prr = F * P0.topLeftCorner(5, 5) * F.transpose() + t.process_noise;
  EXPECT_LT((P.topLeftCorner(5, 5) - Prr).cwiseAbs().maxCoeff(), 1e-14);
  // The bias random walk grows with the distance driven.
  EXPECT_NEAR(t.process_noise(3, 3), o.scale_bias_var_per_m * 0.8 / (1.0 + s.odometry_bias()(0)),
              1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(P);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-12);
  EXPECT_EQ(s.landmark_count(), 2);
  EXPECT_EQ(s.Offset(1), 7);
}

TEST(OdometryBias, ForOptionsUsesThePriorSigmas) {
  EkfOptions o;
  o.estimate_odometry_bias = false;
  EXPECT_EQ(EkfState::ForOptions({}, Eigen::Matrix3d::Zero(), o).robot_dim(), 3);
  o.estimate_odometry_bias = true;
  o.scale_bias_prior_sigma = 0.1;
  o.heading_bias_prior_sigma_rad_per_m = 0.02;
  const EkfState s = EkfState::ForOptions({}, Eigen::Matrix3d::Zero(), o);
  EXPECT_TRUE(s.estimates_odometry_bias());
  EXPECT_EQ(s.odometry_bias(), Eigen::Vector2d::Zero());
  EXPECT_NEAR(s.odometry_bias_covariance()(0, 0), 0.01, 1e-15);
  EXPECT_NEAR(s.odometry_bias_covariance()(1, 1), 4e-4, 1e-15);
  EXPECT_EQ(s.odometry_bias_covariance()(0, 1), 0.0);
}

TEST(OdometryBias, ValidateRejectsANonPositivePriorSigma) {
  EkfOptions o;
  o.scale_bias_prior_sigma = 0.0;
  ASSERT_TRUE(o.Validate().has_value());
  EXPECT_NE(o.Validate()->find("scale_bias_prior_sigma"), std::string::npos);
  o = EkfOptions{};
  o.heading_bias_var_per_m = -1.0;
  ASSERT_TRUE(o.Validate().has_value());
  EXPECT_NE(o.Validate()->find("heading_bias_var_per_m"), std::string::npos);
}

// Drives circles around a ring of landmarks with a biased odometry (the simulator's
// model); returns the filter at the end.
EkfSlam DriveBiased(double scale, double drift, bool estimate, std::uint64_t seed,
                    double* max_err) {
  sim::GaussianStream rng(seed);
  testing::SyntheticWorld w = testing::RingWorld(8, 5.0, rng);
  w.sigma_range_m = 0.05;
  w.sigma_bearing_rad = geometry::DegToRad(1.0);
  w.max_range_m = 7.0;
  w.half_fov_rad = geometry::DegToRad(30.0);
  SlamOptions opt;
  opt.ekf.estimate_odometry_bias = estimate;
  opt.ekf.trans_var_per_m = estimate ? 1e-4 : opt.ekf.trans_var_per_m;
  opt.ekf.rot_var_per_m = estimate ? 1e-5 : opt.ekf.rot_var_per_m;
  opt.smoother_history = SmootherHistory::kNone;
  Pose2 truth{2.0, 0.0, geometry::kPi / 2};
  EkfSlam slam(opt, truth);
  *max_err = 0.0;
  const auto incs = testing::CircleIncrements(2.0, 200, 3);
  for (size_t k = 0; k < incs.size(); ++k) {
    const OdometryIncrement& u = incs[k];
    truth = geometry::ApplyIncrement(truth, u);
    slam.Predict(Biased(u, scale, drift));
    if (k % 4 == 0) {
      // Only look outwards and only half of the time: stretches without landmarks.
      if ((k / 50) % 2 == 0) slam.Update(w.Observe(truth, rng, nullptr));
    }
    *max_err =
        std::max(*max_err, std::hypot(slam.pose().x_m - truth.x_m, slam.pose().y_m - truth.y_m));
  }
  return slam;
}

TEST(OdometryBias, TheFilterLearnsTheScaleAndHeadingBias) {
  double err_est = 0, err_plain = 0;
  const EkfSlam with = DriveBiased(0.03, 0.012, true, 7, &err_est);
  DriveBiased(0.03, 0.012, false, 7, &err_plain);
  const Eigen::Vector2d b = with.state().odometry_bias();
  const Eigen::Matrix2d B = with.state().odometry_bias_covariance();
  EXPECT_LT(std::abs(b(0) - 0.03), 3.0 * std::sqrt(B(0, 0)));
  EXPECT_LT(std::abs(b(1) - 0.012), 3.0 * std::sqrt(B(1, 1)));
  EXPECT_LT(std::sqrt(B(1, 1)), 0.004);  // learnt, not the 0.03 prior
  EXPECT_LT(err_est, err_plain);
}

TEST(OdometryBias, UnbiasedOdometryGivesABiasEstimateNearZero) {
  double err = 0;
  const EkfSlam slam = DriveBiased(0.0, 0.0, true, 11, &err);
  const Eigen::Vector2d b = slam.state().odometry_bias();
  const Eigen::Matrix2d B = slam.state().odometry_bias_covariance();
  EXPECT_LT(std::abs(b(0)), 3.0 * std::sqrt(B(0, 0)));
  EXPECT_LT(std::abs(b(1)), 3.0 * std::sqrt(B(1, 1)));
}

}  // namespace
}  // namespace salsa::slam
