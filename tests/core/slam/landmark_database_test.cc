#include "core/slam/landmark_database.h"

#include <gtest/gtest.h>

#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using testing::RandomDescriptors;

bool SameRow(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L2) == 0.0; }

TEST(LandmarkDatabase, AddKeepsFirstSightingAndTimes) {
  sim::GaussianStream rng(1);
  LandmarkDatabase db(64, 32);
  const cv::Mat d = RandomDescriptors(10, rng);
  EXPECT_EQ(db.Add(d, 3, 1.5), 0);
  EXPECT_EQ(db.Add(d, 4, 2.0), 1);
  const Landmark& lm = db[0];
  EXPECT_EQ(lm.descriptors.rows, 10);
  EXPECT_EQ(lm.anchor_rows, 10);
  EXPECT_EQ(lm.times_observed, 1);
  EXPECT_EQ(lm.first_seen_frame, 3);
  EXPECT_DOUBLE_EQ(lm.first_seen_travel_m, 1.5);
}

TEST(LandmarkDatabase, LargeFirstSightingIsSubsampledToTheBound) {
  sim::GaussianStream rng(2);
  LandmarkDatabase db(8, 4);
  db.Add(RandomDescriptors(20, rng), 0, 0.0);
  EXPECT_EQ(db[0].descriptors.rows, 8);
  EXPECT_EQ(db[0].anchor_rows, 4);
}

TEST(LandmarkDatabase, SightingAddsOnlyUnmatchedRows) {
  sim::GaussianStream rng(3);
  LandmarkDatabase db(64, 32);
  db.Add(RandomDescriptors(5, rng), 0, 0.0);
  const cv::Mat obs = RandomDescriptors(4, rng);
  db.RecordSighting(0, obs, {true, false, true, false}, 7, 3.0);
  const Landmark& lm = db[0];
  EXPECT_EQ(lm.descriptors.rows, 7);
  EXPECT_TRUE(SameRow(lm.descriptors.row(5), obs.row(1)));
  EXPECT_TRUE(SameRow(lm.descriptors.row(6), obs.row(3)));
  EXPECT_EQ(lm.times_observed, 2);
  EXPECT_EQ(lm.last_seen_frame, 7);
  EXPECT_DOUBLE_EQ(lm.last_seen_travel_m, 3.0);
  EXPECT_EQ(lm.first_seen_frame, 0);
}

TEST(LandmarkDatabase, FullSetEvictsOldestNonAnchorRowsAndKeepsAnchors) {
  sim::GaussianStream rng(4);
  LandmarkDatabase db(6, 2);
  const cv::Mat first = RandomDescriptors(4, rng);
  db.Add(first, 0, 0.0);
  const cv::Mat a = RandomDescriptors(2, rng);  // fills rows 4, 5
  db.RecordSighting(0, a, {}, 1, 1.0);
  const cv::Mat b = RandomDescriptors(3, rng);  // overwrites rows 2, 3, 4
  db.RecordSighting(0, b, {}, 2, 2.0);
  const Landmark& lm = db[0];
  ASSERT_EQ(lm.descriptors.rows, 6);
  EXPECT_TRUE(SameRow(lm.descriptors.row(0), first.row(0)));  // anchors survive
  EXPECT_TRUE(SameRow(lm.descriptors.row(1), first.row(1)));
  EXPECT_TRUE(SameRow(lm.descriptors.row(2), b.row(0)));
  EXPECT_TRUE(SameRow(lm.descriptors.row(3), b.row(1)));
  EXPECT_TRUE(SameRow(lm.descriptors.row(4), b.row(2)));
  EXPECT_TRUE(SameRow(lm.descriptors.row(5), a.row(1)));  // newest of the old survives
}

}  // namespace
}  // namespace salsa::slam
