#include "harness/figures/label_placement.h"

#include <gtest/gtest.h>

namespace salsa::harness::figure {
namespace {

const cv::Rect kBounds(0, 0, 400, 300);

TEST(LabelPlacement, AFreeLabelGoesRightAndBelowItsPointUnmoved) {
  const auto placed = PlaceLabels({{{100.0, 100.0}, {40, 14}}}, kBounds);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_FALSE(placed[0].moved);
  EXPECT_EQ(placed[0].box, cv::Rect(100 + kLabelGapPx, 100 + kLabelGapPx, 40, 14));
}

TEST(LabelPlacement, TwoLabelsAtTheSameSpotDoNotOverlap) {
  const LabelRequest q{{200.0, 150.0}, {60, 14}};
  const auto placed = PlaceLabels({q, q, q}, kBounds);
  ASSERT_EQ(placed.size(), 3u);
  EXPECT_TRUE((placed[0].box & placed[1].box).empty());
  EXPECT_TRUE((placed[0].box & placed[2].box).empty());
  EXPECT_TRUE((placed[1].box & placed[2].box).empty());
  for (const auto& p : placed) EXPECT_EQ((p.box & kBounds), p.box);  // all inside
}

TEST(LabelPlacement, ALabelAvoidsReservedMarksAndGetsALeaderWhenPushedFar) {
  const cv::Point2d a(200.0, 150.0);
  // Everything in the first ring taken: the label must go farther and say so.
  const std::vector<cv::Rect> reserved{{140, 100, 120, 100}};
  const auto placed = PlaceLabels({{a, {40, 14}}}, kBounds, reserved);
  EXPECT_TRUE((placed[0].box & reserved[0]).empty());
  EXPECT_TRUE(placed[0].moved);
}

TEST(LabelPlacement, NearTheRightEdgeTheLabelGoesLeftInsideTheBounds) {
  const auto placed = PlaceLabels({{{395.0, 150.0}, {50, 14}}}, kBounds);
  EXPECT_EQ((placed[0].box & kBounds), placed[0].box);
  EXPECT_LT(placed[0].box.x + placed[0].box.width, 395);
}

TEST(LabelPlacement, ManyLabelsOnOnePointAreDeterministic) {
  std::vector<LabelRequest> q(12, {{200.0, 150.0}, {50, 14}});
  EXPECT_EQ(PlaceLabels(q, kBounds).size(), 12u);
  const auto a = PlaceLabels(q, kBounds), b = PlaceLabels(q, kBounds);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].box, b[i].box);
}

TEST(LabelPlacement, TheLeaderEndsOnTheBoxEdgeNearestTheAnchor) {
  const cv::Rect box(50, 60, 40, 10);
  EXPECT_EQ(NearestPointOnBox(box, {20.0, 65.0}), cv::Point2d(50.0, 65.0));
  EXPECT_EQ(NearestPointOnBox(box, {200.0, 0.0}), cv::Point2d(89.0, 60.0));
}

}  // namespace
}  // namespace salsa::harness::figure
