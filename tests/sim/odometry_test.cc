// Odometry: exact increments, the noise model's moments, and the drift figure.
#include "sim/odometry.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "core/geometry/angles.h"
#include "sim/drive.h"
#include "sim/pose.h"

namespace salsa::sim {
namespace {

TEST(OdometryIncrement, RoundTripsBetweenPoses) {
  const Pose2D a{0.3, -1.2, 2.9}, b{-0.7, 0.4, -2.8};
  const Pose2D c = ApplyIncrement(a, IncrementBetween(a, b));
  EXPECT_NEAR(c.x_m, b.x_m, 1e-12);
  EXPECT_NEAR(c.y_m, b.y_m, 1e-12);
  EXPECT_NEAR(geometry::WrapAngle(c.theta_rad - b.theta_rad), 0.0, 1e-12);
}

TEST(OdometryIncrement, PureRotationIsAllInTheFirstRotation) {
  const OdometryReading r = IncrementBetween({1, 2, 3.0}, {1, 2, -3.0});
  EXPECT_EQ(r.dtrans_m, 0.0);
  EXPECT_EQ(r.drot2_rad, 0.0);
  EXPECT_NEAR(r.drot1_rad, 2 * M_PI - 6.0, 1e-12);
}

TEST(OdometryIncrement, IsTheCoreIncrementWithItsWrapAndThreshold) {
  // A half turn wraps to +pi (geometry::WrapAngle's (-pi, pi]).
  EXPECT_EQ(IncrementBetween({0, 0, 0}, {0, 0, M_PI}).drot1_rad, M_PI);
  EXPECT_EQ(IncrementBetween({0, 0, M_PI / 2}, {0, 0, -M_PI / 2}).drot1_rad, M_PI);
  // Shorter than geometry::kPureRotationBelow_m: a pure rotation; longer: a move.
  EXPECT_EQ(IncrementBetween({0, 0, 0}, {0.5e-12, 0, 0.2}).dtrans_m, 0.0);
  const OdometryReading moved = IncrementBetween({0, 0, 0}, {0, 2e-12, 0.2});
  EXPECT_EQ(moved.dtrans_m, 2e-12);
  EXPECT_NEAR(moved.drot1_rad, M_PI / 2, 1e-12);
}

TEST(OdometryNoise, NoiseFreeIncrementsIntegrateToTheTruePoseExactly) {
  OdometryOptions zero{0, 0, 0, 0, 0, 0};
  ASSERT_TRUE(zero.IsNoiseFree());
  OdometryNoise noise(zero, OdometrySeeds::FromScenarioSeed(1));
  const Pose2D start{1, 1, 0.2};
  const auto truth = DriveTrajectory(start, {{4, 1}, {4, 3.5}, {1.5, 3}, {1, 1}}, DriveOptions{});
  Pose2D dead = start;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    dead = ApplyIncrement(dead, noise.Corrupt(IncrementBetween(truth[k - 1], truth[k])));
  }
  EXPECT_NEAR(dead.x_m, truth.back().x_m, 1e-9);
  EXPECT_NEAR(dead.y_m, truth.back().y_m, 1e-9);
  EXPECT_NEAR(geometry::WrapAngle(dead.theta_rad - truth.back().theta_rad), 0.0, 1e-9);
}

TEST(OdometryNoise, SampleMeanAndCovarianceMatchTheModel) {
  const OdometryOptions o{0.1, 0.2, 0.3, 0.4, 0.03, 0.02};
  OdometryNoise noise(o, OdometrySeeds::FromScenarioSeed(42));
  const OdometryReading truth{0.1, 0.5, -0.2};
  const Eigen::Vector3d mean_model(0.1, 0.5 * 1.03, -0.2 + 0.02 * 0.5);
  const Eigen::Vector3d var_model(0.1 * 0.01 + 0.2 * 0.25, 0.3 * 0.25 + 0.4 * (0.01 + 0.04),
                                  0.1 * 0.04 + 0.2 * 0.25);
  constexpr int kN = 40000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum2 = Eigen::Matrix3d::Zero();
  for (int i = 0; i < kN; ++i) {
    const OdometryReading r = noise.Corrupt(truth);
    const Eigen::Vector3d v(r.drot1_rad, r.dtrans_m, r.drot2_rad);
    sum += v;
    sum2 += v * v.transpose();
  }
  const Eigen::Vector3d mean = sum / kN;
  const Eigen::Matrix3d cov = sum2 / kN - mean * mean.transpose();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean(i), mean_model(i), 4 * std::sqrt(var_model(i) / kN)) << i;
    EXPECT_NEAR(cov(i, i), var_model(i), 4 * var_model(i) * std::sqrt(2.0 / kN)) << i;
    for (int j = 0; j < i; ++j) {
      EXPECT_LT(std::abs(cov(i, j)) / std::sqrt(cov(i, i) * cov(j, j)), 4 / std::sqrt(double(kN)));
    }
  }
}

TEST(OdometryNoise, SameSeedsSameReadingsAndStreamsAreIndependent) {
  const auto seeds = OdometrySeeds::FromScenarioSeed(9);
  EXPECT_NE(seeds.rot1, seeds.trans);
  EXPECT_NE(seeds.trans, seeds.rot2);
  EXPECT_EQ(seeds.rot1, DeriveSeed(9, "odometry.rot1"));
  OdometryNoise a(OdometryOptions{}, seeds), b(OdometryOptions{}, seeds);
  for (int i = 0; i < 100; ++i) {
    const OdometryReading t{0.01 * i, 0.008, -0.003};
    const OdometryReading ra = a.Corrupt(t), rb = b.Corrupt(t);
    EXPECT_EQ(ra.drot1_rad, rb.drot1_rad);
    EXPECT_EQ(ra.dtrans_m, rb.dtrans_m);
    EXPECT_EQ(ra.drot2_rad, rb.drot2_rad);
  }
}

// Mean final dead-reckoning position error over seeds, as a fraction of the
// distance driven, with the default options at the default 50 Hz tick.
double DriftFraction(const Pose2D& start, const std::vector<Waypoint>& path) {
  const auto truth = DriveTrajectory(start, path, DriveOptions{});
  double distance = 0;
  for (std::size_t k = 1; k < truth.size(); ++k)
    distance += IncrementBetween(truth[k - 1], truth[k]).dtrans_m;
  double error_sum = 0;
  constexpr int kSeeds = 40;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    OdometryNoise noise(OdometryOptions{}, OdometrySeeds::FromScenarioSeed(seed));
    Pose2D dead = start;
    for (std::size_t k = 1; k < truth.size(); ++k) {
      dead = ApplyIncrement(dead, noise.Corrupt(IncrementBetween(truth[k - 1], truth[k])));
    }
    error_sum += std::hypot(dead.x_m - truth.back().x_m, dead.y_m - truth.back().y_m);
  }
  return error_sum / kSeeds / distance;
}

TEST(OdometryNoise, DefaultsDriftTwoToFivePercentOfDistance) {
  // An open 10 m path with two turns, a 14 m rectangular loop, a 40 m double loop.
  const double open = DriftFraction({0, 0, 0}, {{4, 0}, {4, 3}, {7, 3}});
  const double loop = DriftFraction({0, 0, 0}, {{4, 0}, {4, 3}, {0, 3}, {0, 0}});
  const double twice =
      DriftFraction({0, 0, 0}, {{6, 0}, {6, 4}, {0, 4}, {0, 0}, {6, 0}, {6, 4}, {0, 4}, {0, 0}});
  RecordProperty("drift_open_percent", std::to_string(100 * open));
  RecordProperty("drift_loop_percent", std::to_string(100 * loop));
  RecordProperty("drift_double_loop_percent", std::to_string(100 * twice));
  EXPECT_GE(twice, 0.02);
  EXPECT_LE(twice, 0.05);
  EXPECT_GE(open, 0.02);
  EXPECT_LE(open, 0.05);
  EXPECT_GE(loop, 0.02);
  EXPECT_LE(loop, 0.05);
}

}  // namespace
}  // namespace salsa::sim
