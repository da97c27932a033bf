#include "harness/metrics/consistency.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <random>

namespace salsa::harness {
namespace {

using geometry::Pose2;

TEST(Consistency, SamplesDrawnFromTheCovarianceAreConsistent) {
  // Errors drawn from N(0, P): mean NEES near 3, ~95 % inside the bounds.
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix3d p;
  p << 0.04, 0.01, 0.0, 0.01, 0.02, 0.001, 0.0, 0.001, 0.005;
  const Eigen::Matrix3d l = p.llt().matrixL();
  std::vector<Pose2> truth, est;
  std::vector<Eigen::Matrix3d> covs;
  for (int i = 0; i < 4000; ++i) {
    // One draw per statement (argument order is unspecified; gcc's, right to left).
    const double z = n(rng), y = n(rng), x = n(rng);
    const Eigen::Vector3d e = l * Eigen::Vector3d(x, y, z);
    truth.push_back({0.01 * i, 0.0, 0.1});
    est.push_back({0.01 * i + e.x(), e.y(), 0.1 + e.z()});
    covs.push_back(p);
  }
  const ConsistencyMetrics m = ComputeConsistency(truth, est, covs);
  EXPECT_EQ(m.samples, 4000);
  EXPECT_NEAR(m.nees_pose_mean, 3.0, 0.2);
  EXPECT_NEAR(m.nees_pose_in_bounds_frac, 0.95, 0.015);
}

TEST(Consistency, AnOverconfidentFilterFallsOutsideTheBounds) {
  std::vector<Pose2> truth(10, Pose2{0, 0, 0}), est(10, Pose2{0.1, 0.1, 0.05});
  std::vector<Eigen::Matrix3d> covs(10, Eigen::Matrix3d::Identity() * 1e-4);
  const ConsistencyMetrics m = ComputeConsistency(truth, est, covs);
  EXPECT_GT(m.nees_pose_mean, 9.348);
  EXPECT_DOUBLE_EQ(m.nees_pose_in_bounds_frac, 0.0);
}

TEST(Consistency, AKidnapIsFlaggedAsSpikesFromItsFirstStep) {
  // Consistent to step 5, then 0.5 m off with a 5 cm sigma: NEES 100 > 16.27.
  std::vector<Pose2> truth(10, Pose2{0, 0, 0}), est(10, Pose2{0, 0, 0});
  for (int i = 5; i < 10; ++i) est[i] = Pose2{0.5, 0, 0};
  std::vector<Eigen::Matrix3d> covs(10, Eigen::Matrix3d::Identity() * 0.0025);
  const ConsistencyMetrics m = ComputeConsistency(truth, est, covs);
  EXPECT_EQ(m.spikes, 5);
  EXPECT_EQ(m.first_spike, 5);
  est[7] = Pose2{0.15, 0, 0};  // NEES 9: inside the 95 % bound, no spike
  EXPECT_EQ(ComputeConsistency(truth, est, covs).spikes, 4);
}

TEST(Consistency, AConsistentFilterRarelySpikes) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 0.1);
  std::vector<Pose2> truth, est;
  for (int i = 0; i < 10000; ++i) {
    truth.push_back({0, 0, 0});
    est.push_back({n(rng), n(rng), n(rng)});
  }
  const std::vector<Eigen::Matrix3d> covs(10000, Eigen::Matrix3d::Identity() * 0.01);
  const ConsistencyMetrics m = ComputeConsistency(truth, est, covs);
  EXPECT_NEAR(m.spikes, 10, 8);  // 0.1 % of the steps
}

TEST(Consistency, EmptyRunIsNaN) {
  const ConsistencyMetrics m = ComputeConsistency({}, {}, {});
  EXPECT_EQ(m.samples, 0);
  EXPECT_TRUE(std::isnan(m.nees_pose_mean));
  EXPECT_TRUE(std::isnan(m.nees_pose_in_bounds_frac));
}

}  // namespace
}  // namespace salsa::harness
