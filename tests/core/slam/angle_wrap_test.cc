// Bearings near +-180 deg and headings crossing +-pi associate and update correctly.
#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/ekf_slam.h"
#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using AD = AssociationDecision;
using geometry::DegToRad;
using geometry::kPi;
using geometry::Pose2;
using geometry::WrapAngle;

TEST(AngleWrap, LandmarkStraightBehindAssociatesWhicheverSideTheBearingFalls) {
  sim::GaussianStream rng(21);
  const cv::Mat desc = testing::RandomDescriptors(12, rng);
  const Eigen::Vector2d landmark{-3.0, 0.0};  // bearing exactly 180 deg
  const Eigen::Matrix2d R = Eigen::Vector2d(0.05 * 0.05, std::pow(DegToRad(1.0), 2)).asDiagonal();
  EkfSlam slam(SlamOptions{}, Pose2{});
  int positive = 0, negative = 0;
  for (int frame = 0; frame < 30; ++frame) {
    const double bearing = WrapAngle(kPi + DegToRad(1.0) * rng.Standard());
    (bearing > 0 ? positive : negative)++;
    const UpdateSummary s = slam.Update(std::vector{testing::MakeObservation(
        3.0 + 0.05 * rng.Standard(), bearing, R, testing::NoisyCopy(desc, 0.02, rng))});
    if (frame == 0) {
      EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
    } else {
      EXPECT_EQ(s.outcomes[0].decision, AD::kAssociated) << "frame " << frame;
      EXPECT_LT(s.outcomes[0].nis, 13.8);  // chi2(2) at 0.999
    }
  }
  ASSERT_GT(positive, 0);
  ASSERT_GT(negative, 0);
  EXPECT_EQ(slam.landmark_count(), 1);
  EXPECT_LT((slam.state().landmark(0) - landmark).norm(), 0.05);
}

TEST(AngleWrap, HeadingCrossingPiKeepsAssociatingAndStaysWrapped) {
  sim::GaussianStream world_rng(31), odo_rng(32), sensor_rng(33);
  const testing::SyntheticWorld world = testing::RingWorld(12, 4.0, world_rng);
  SlamOptions options;
  Pose2 truth{0.0, 0.0, DegToRad(170.0)};
  EkfSlam slam(options, truth);
  slam.Update(world.Observe(truth, sensor_rng, nullptr));
  ASSERT_EQ(slam.landmark_count(), 12);
  // Turn in place from 170 to 190 deg and back, twice, then drive across the circle
  // heading -pi.
  std::vector<geometry::OdometryIncrement> moves;
  for (int lap = 0; lap < 2; ++lap) {
    for (int i = 0; i < 10; ++i) moves.push_back({DegToRad(2.0), 0.0, 0.0});
    for (int i = 0; i < 10; ++i) moves.push_back({DegToRad(-2.0), 0.0, 0.0});
  }
  for (int i = 0; i < 5; ++i) moves.push_back({DegToRad(2.0), 0.0, 0.0});  // now at 180
  for (int i = 0; i < 20; ++i) moves.push_back({0.0, 0.1, 0.0});
  bool crossed = false;
  int observations = 0, associated = 0;
  for (const auto& u : moves) {
    const double before = truth.theta_rad;
    truth = geometry::ApplyIncrement(truth, u);
    crossed |= (before > 0) != (truth.theta_rad > 0) && std::abs(before) > 3.0;
    slam.Predict(testing::NoisyOdometry(u, options.ekf, odo_rng));
    std::vector<int> ids;
    const UpdateSummary s = slam.Update(world.Observe(truth, sensor_rng, &ids));
    for (size_t i = 0; i < ids.size(); ++i) {
      ++observations;
      // About 1 % of true observations fall outside the 0.99 gate and do nothing.
      if (s.outcomes[i].decision != AD::kAssociated) continue;
      ++associated;
      EXPECT_EQ(s.outcomes[i].landmark_id, ids[i]);  // frame 0 created them in world order
    }
    const double theta = slam.pose().theta_rad;
    EXPECT_GT(theta, -kPi);
    EXPECT_LE(theta, kPi);
    const double sigma = std::sqrt(slam.pose_covariance()(2, 2));
    EXPECT_LT(std::abs(WrapAngle(theta - truth.theta_rad)), 4.0 * sigma + 1e-3);
  }
  EXPECT_TRUE(crossed);
  EXPECT_GE(associated, 0.97 * observations);
  EXPECT_EQ(slam.landmark_count(), 12);
  EXPECT_LT((slam.pose().translation() - truth.translation()).norm(), 0.1);
}

}  // namespace
}  // namespace salsa::slam
