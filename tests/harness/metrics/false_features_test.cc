#include "harness/metrics/false_features.h"

#include <gtest/gtest.h>

namespace salsa::harness {
namespace {

// A 10 x 10 id image: left half wall (-2), right half feature object 0,
// bottom row floor (-4).
cv::Mat Ids() {
  cv::Mat ids(10, 10, CV_32S, cv::Scalar(-2));
  ids(cv::Rect(5, 0, 5, 10)).setTo(0);
  ids.row(9).setTo(-4);
  return ids;
}

cv::Mat Box(cv::Rect r) {
  cv::Mat m = cv::Mat::zeros(10, 10, CV_8U);
  m(r).setTo(255);
  return m;
}

TEST(FalseSurface, NamesMatchTheReportKeys) {
  EXPECT_STREQ(ToString(FalseSurface::kPartObject), "part_of_object");
  EXPECT_STREQ(ToString(FalseSurface::kWall), "wall");
  EXPECT_STREQ(ToString(FalseSurface::kFloor), "floor");
  EXPECT_STREQ(ToString(FalseSurface::kOther), "other");
  EXPECT_STREQ(ToString(FalseSurface::kNothing), "nothing");
}

TEST(SurfaceUnder, NamesTheSurfaceUnderMostOfTheMask) {
  const cv::Mat ids = Ids();
  EXPECT_EQ(SurfaceUnder(Box({0, 0, 3, 3}), ids), FalseSurface::kWall);
  EXPECT_EQ(SurfaceUnder(Box({0, 9, 10, 1}), ids), FalseSurface::kFloor);
  // 3 of 4 columns on the object: its largest share, below no true-feature rule here.
  EXPECT_EQ(SurfaceUnder(Box({4, 0, 4, 4}), ids), FalseSurface::kPartObject);
  cv::Mat other = ids.clone();
  other(cv::Rect(0, 0, 2, 2)).setTo(-3);
  EXPECT_EQ(SurfaceUnder(Box({0, 0, 2, 2}), other), FalseSurface::kOther);
  other(cv::Rect(0, 0, 2, 2)).setTo(-1);
  EXPECT_EQ(SurfaceUnder(Box({0, 0, 2, 2}), other), FalseSurface::kNothing);
}

TEST(SurfaceUnder, TiesGoToTheEarlierSurfaceAndAnEmptyMaskIsNothing) {
  const cv::Mat ids = Ids();
  // 2 wall pixels, 2 object pixels: the object comes first in FalseSurface.
  EXPECT_EQ(SurfaceUnder(Box({3, 0, 4, 1}), ids), FalseSurface::kPartObject);
  EXPECT_EQ(SurfaceUnder(cv::Mat::zeros(10, 10, CV_8U), ids), FalseSurface::kNothing);
}

TEST(FalseFeatureCounts, CountsEachSurfaceInItsOwnField) {
  FalseFeatureCounts c;
  c.Add(FalseSurface::kWall);
  c.Add(FalseSurface::kWall);
  c.Add(FalseSurface::kOther);
  c.Add(FalseSurface::kFloor);
  c.Add(FalseSurface::kNothing);
  c.Add(FalseSurface::kPartObject);
  EXPECT_EQ(c.wall, 2);
  EXPECT_EQ(c.other, 1);
  EXPECT_EQ(c.floor, 1);
  EXPECT_EQ(c.nothing, 1);
  EXPECT_EQ(c.part_object, 1);
  EXPECT_EQ(c.Total(), 6);
}

}  // namespace
}  // namespace salsa::harness
