#include "core/slam/descriptor_matching.h"

#include <gtest/gtest.h>

#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using testing::NoisyCopy;
using testing::RandomDescriptors;

TEST(MatchDescriptors, NoisyViewOfTheSameKeypointsMatchesEveryRow) {
  sim::GaussianStream rng(1);
  const cv::Mat base = RandomDescriptors(10, rng);
  const DescriptorMatch m = MatchDescriptors(NoisyCopy(base, 0.02, rng), base, 0.8);
  EXPECT_EQ(m.matches, 10);
  for (bool b : m.observation_row_matched) EXPECT_TRUE(b);
}

TEST(MatchDescriptors, UnrelatedDescriptorsDoNotMatch) {
  sim::GaussianStream rng(2);
  const DescriptorMatch m =
      MatchDescriptors(RandomDescriptors(10, rng), RandomDescriptors(40, rng), 0.8);
  EXPECT_LE(m.matches, 1);
}

TEST(MatchDescriptors, RepeatedViewsInTheLandmarkSetStillMatch) {
  // The landmark set holds three views of the same five keypoints: ratio testing
  // inside the landmark set would reject every one of them.
  sim::GaussianStream rng(3);
  const cv::Mat base = RandomDescriptors(5, rng);
  cv::Mat set;
  for (int v = 0; v < 3; ++v) set.push_back(NoisyCopy(base, 0.01, rng));
  EXPECT_EQ(MatchDescriptors(NoisyCopy(base, 0.01, rng), set, 0.8).matches, 5);
}

TEST(MatchDescriptors, PartialOverlapCountsOnlySharedKeypoints) {
  sim::GaussianStream rng(4);
  const cv::Mat shared = RandomDescriptors(4, rng);
  cv::Mat obs = NoisyCopy(shared, 0.02, rng);
  obs.push_back(RandomDescriptors(6, rng));
  const DescriptorMatch m = MatchDescriptors(obs, shared, 0.8);
  EXPECT_EQ(m.matches, 4);
  for (int r = 0; r < 4; ++r) EXPECT_TRUE(m.observation_row_matched[r]);
}

TEST(MatchDescriptors, PairsEachMatchedRowWithItsNearestLandmarkRow) {
  sim::GaussianStream rng(6);
  const cv::Mat base = RandomDescriptors(5, rng);
  cv::Mat set = NoisyCopy(base, 0.05, rng);    // rows 0-4: a far view
  set.push_back(NoisyCopy(base, 0.005, rng));  // rows 5-9: a near view of the same keypoints
  cv::Mat obs = NoisyCopy(base, 0.005, rng);
  obs.push_back(RandomDescriptors(2, rng));  // rows 5, 6: not on the landmark
  const DescriptorMatch m = MatchDescriptors(obs, set, 0.8);
  ASSERT_EQ(m.landmark_row.size(), 7u);
  for (int r = 0; r < 5; ++r) EXPECT_EQ(m.landmark_row[r], 5 + r);
  EXPECT_EQ(m.landmark_row[5], -1);
  EXPECT_EQ(m.landmark_row[6], -1);
}

TEST(MatchDescriptors, OneRowObservationCannotBeRatioTested) {
  sim::GaussianStream rng(5);
  const cv::Mat base = RandomDescriptors(3, rng);
  EXPECT_EQ(MatchDescriptors(base.row(0).clone(), base, 0.8).matches, 0);
  EXPECT_EQ(MatchDescriptors(cv::Mat(), base, 0.8).matches, 0);
  EXPECT_EQ(MatchDescriptors(base, cv::Mat(), 0.8).matches, 0);
}

}  // namespace
}  // namespace salsa::slam
