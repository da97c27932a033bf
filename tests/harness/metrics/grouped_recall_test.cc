#include "harness/metrics/grouped_recall.h"

#include <gtest/gtest.h>

#include <cmath>

namespace salsa::harness {
namespace {

ObjectRecall Frames(int eligible, int detected) {
  ObjectRecall r;
  r.frames_eligible = eligible;
  r.frames_detected = detected;
  return r;
}

TEST(PoolRecall, PoolsFramesNotObjectRecalls) {
  // Object 0: 10 of 10 frames; object 1: 0 of 30. Pooled by frames 10 / 40,
  // not the mean of the objects' recalls (0.5).
  const std::map<int, ObjectRecall> per_object = {{0, Frames(10, 10)}, {1, Frames(30, 0)}};
  const auto pooled = PoolRecall(per_object, {{0, {"poster"}}, {1, {"poster"}}});
  ASSERT_EQ(pooled.size(), 1u);
  const GroupRecall& p = pooled.at("poster");
  EXPECT_EQ(p.objects, 2);
  EXPECT_EQ(p.frames_eligible, 40);
  EXPECT_EQ(p.frames_detected, 10);
  EXPECT_DOUBLE_EQ(p.recall, 0.25);
}

TEST(PoolRecall, AnObjectCountsInEachOfItsGroupsOnce) {
  const std::map<int, ObjectRecall> per_object = {
      {0, Frames(4, 1)}, {1, Frames(6, 3)}, {2, Frames(5, 5)}};
  const auto pooled =
      PoolRecall(per_object, {{0, {"dark", "low_texture", "dark"}}, {1, {"dark"}}, {2, {}}});
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_EQ(pooled.at("dark").objects, 2);
  EXPECT_EQ(pooled.at("dark").frames_eligible, 10);
  EXPECT_DOUBLE_EQ(pooled.at("dark").recall, 0.4);
  EXPECT_EQ(pooled.at("low_texture").objects, 1);
  EXPECT_DOUBLE_EQ(pooled.at("low_texture").recall, 0.25);
}

TEST(PoolRecall, SkipsObjectsWithoutGroupsAndGivesNanForNoEligibleFrame) {
  const std::map<int, ObjectRecall> per_object = {{0, Frames(0, 0)}, {7, Frames(3, 3)}};
  const auto pooled = PoolRecall(per_object, {{0, {"repetitive"}}, {5, {"busy"}}});
  ASSERT_EQ(pooled.size(), 1u);
  EXPECT_EQ(pooled.at("repetitive").objects, 1);
  EXPECT_TRUE(std::isnan(pooled.at("repetitive").recall));
}

}  // namespace
}  // namespace salsa::harness
