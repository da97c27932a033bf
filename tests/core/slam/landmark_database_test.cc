#include "core/slam/landmark_database.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using testing::RandomDescriptors;

bool SameRow(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L2) == 0.0;
}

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

std::vector<Eigen::Vector2d> Offsets(int n, double base) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) out.emplace_back(base + i, -base - i);
  return out;
}

TEST(LandmarkDatabase, RowOffsetsFollowTheirRows) {
  sim::GaussianStream rng(5);
  LandmarkDatabase db(6, 2);
  db.Add(RandomDescriptors(4, rng), 0, 0.0, Offsets(4, 0.0));
  db.RecordSighting(0, RandomDescriptors(3, rng), {false, true, false}, 1, 1.0, Offsets(3, 10.0));
  ASSERT_EQ(db[0].descriptors.rows, 6);
  ASSERT_EQ(db[0].row_offsets_m.size(), 6u);
  EXPECT_EQ(db[0].row_offsets_m[4], Eigen::Vector2d(10.0, -10.0));  // row 0 of the sighting
  EXPECT_EQ(db[0].row_offsets_m[5], Eigen::Vector2d(12.0, -12.0));  // row 2
  db.RecordSighting(0, RandomDescriptors(1, rng), {}, 2, 2.0, Offsets(1, 20.0));  // evicts row 2
  EXPECT_EQ(db[0].row_offsets_m[2], Eigen::Vector2d(20.0, -20.0));
  EXPECT_EQ(db[0].row_offsets_m[0], Eigen::Vector2d(0.0, 0.0));  // anchors keep theirs

  LandmarkDatabase sub(4, 2);  // subsampling keeps each kept row's offset
  sub.Add(RandomDescriptors(8, rng), 0, 0.0, Offsets(8, 0.0));
  ASSERT_EQ(sub[0].row_offsets_m.size(), 4u);
  EXPECT_EQ(sub[0].row_offsets_m[1], Eigen::Vector2d(2.0, -2.0));
}

TEST(LandmarkDatabase, ARowStoredWithoutAnOffsetDropsThemAll) {
  sim::GaussianStream rng(6);
  LandmarkDatabase db(64, 32);
  db.Add(RandomDescriptors(4, rng), 0, 0.0, Offsets(4, 0.0));
  db.RecordSighting(0, RandomDescriptors(2, rng), {true, true}, 1, 1.0);  // nothing stored: kept
  EXPECT_EQ(db[0].row_offsets_m.size(), 4u);
  db.RecordSighting(0, RandomDescriptors(2, rng), {}, 2, 2.0);  // rows without offsets
  EXPECT_EQ(db[0].descriptors.rows, 6);
  EXPECT_TRUE(db[0].row_offsets_m.empty());
  db.RecordSighting(0, RandomDescriptors(1, rng), {}, 3, 3.0, Offsets(1, 5.0));  // stays dropped
  EXPECT_TRUE(db[0].row_offsets_m.empty());
  db.Add(RandomDescriptors(3, rng), 4, 4.0);
  EXPECT_TRUE(db[1].row_offsets_m.empty());

  LandmarkDatabase frozen(4, 4);  // every row permanent: a sighting stores nothing, drops nothing
  frozen.Add(RandomDescriptors(4, rng), 0, 0.0, Offsets(4, 0.0));
  frozen.RecordSighting(0, RandomDescriptors(2, rng), {}, 1, 1.0);
  EXPECT_EQ(frozen[0].row_offsets_m.size(), 4u);
}

}  // namespace
}  // namespace salsa::slam
