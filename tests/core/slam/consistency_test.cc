// Monte-Carlo consistency in a pure range-bearing world with known association.
#include "core/slam/consistency.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <string>

#include "core/slam/ekf_slam.h"
#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using geometry::Pose2;

// Two-sided 95 % bounds of chi2(150) / 50: the average NEES of 50 runs x 3 dof.
constexpr int kRuns = 50;
constexpr double kLower = 117.98 / kRuns, kUpper = 185.80 / kRuns;

std::vector<std::string> Keys(const std::vector<int>& ids) {
  std::vector<std::string> keys;
  for (int i : ids) keys.push_back("landmark_" + std::to_string(i));
  return keys;
}

bool SymmetricPsd(const Eigen::MatrixXd& P) {
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-12) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(P, Eigen::EigenvaluesOnly);
  return es.eigenvalues().minCoeff() > -1e-12 * std::max(1.0, P.trace());
}

TEST(PoseNees, WrapsHeadingAndWeighsByCovariance) {
  const Eigen::Matrix3d P = Eigen::Vector3d(0.04, 0.01, 0.0001).asDiagonal();
  EXPECT_NEAR(PoseNees({0.2, 0.0, 3.14}, P, {0.0, 0.1, -3.14}),
              1.0 + 1.0 + std::pow(2 * geometry::kPi - 6.28, 2) / 1e-4, 1e-6);
  EXPECT_TRUE(std::isinf(PoseNees({}, Eigen::Matrix3d::Zero(), {})));
  EXPECT_NEAR(Nis({1.0, 0.0}, Eigen::Matrix2d::Identity() * 4.0), 0.25, 1e-12);
}

TEST(PoseNees, IsTheMahalanobisNormWithTheHeadingErrorWrappedAcrossPi) {
  const Eigen::Matrix3d P = Eigen::Vector3d(0.04, 0.01, 0.0025).asDiagonal();
  const Pose2 truth{1.0, 2.0, geometry::kPi - 0.02};
  const Pose2 estimate{1.2, 1.9, -geometry::kPi + 0.03};  // heading error +0.05 across pi
  const double expected = 0.2 * 0.2 / 0.04 + 0.1 * 0.1 / 0.01 + 0.05 * 0.05 / 0.0025;
  EXPECT_NEAR(PoseNees(estimate, P, truth), expected, 1e-9);
  EXPECT_TRUE(std::isinf(PoseNees({0.1, 0, 0}, Eigen::Matrix3d::Zero(), {0, 0, 0})));
}

TEST(EkfSlamConsistency, AveragePoseNeesOf50RunsLiesInsideChiSquareBounds) {
  const int steps = 120;
  const auto truth_u = testing::CircleIncrements(3.0, 100);
  std::vector<double> nees_sum(steps, 0.0);
  int psd_failures = 0;
  for (int run = 0; run < kRuns; ++run) {
    sim::GaussianStream world_rng(sim::DeriveSeed(run, "world"));
    sim::GaussianStream odo_rng(sim::DeriveSeed(run, "odometry"));
    sim::GaussianStream sensor_rng(sim::DeriveSeed(run, "sensor"));
    testing::SyntheticWorld world = testing::RingWorld(12, 5.0, world_rng);
    world.half_fov_rad = geometry::DegToRad(60.0);
    SlamOptions options;
    EkfSlam slam(options, Pose2{3.0, 0.0, geometry::kPi / 2});
    Pose2 truth{3.0, 0.0, geometry::kPi / 2};
    for (int k = 0; k < steps; ++k) {
      const auto& u = truth_u[k % truth_u.size()];
      truth = geometry::ApplyIncrement(truth, u);
      slam.Predict(testing::NoisyOdometry(u, options.ekf, odo_rng));
      std::vector<int> ids;
      const auto obs = world.Observe(truth, sensor_rng, &ids);
      slam.UpdateWithKnownAssociation(obs, Keys(ids));
      nees_sum[k] += slam.PoseNees(truth);
      if (!SymmetricPsd(slam.state().covariance())) ++psd_failures;
    }
  }
  EXPECT_EQ(psd_failures, 0);
  int inside = 0;
  double total = 0.0;
  for (double s : nees_sum) {
    const double anees = s / kRuns;
    inside += (anees >= kLower && anees <= kUpper) ? 1 : 0;
    total += anees;
  }
  // A consistent filter lands inside the 95 % bounds at about 95 % of the steps.
  EXPECT_GE(inside, static_cast<int>(0.9 * steps)) << "mean ANEES " << total / steps;
  EXPECT_GT(total / steps, kLower);
  EXPECT_LT(total / steps, kUpper);
}

}  // namespace
}  // namespace salsa::slam
