#include "harness/metrics/map_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace salsa::harness {
namespace {

// A 5 m x 4 m room at 0.05 m cells: walls 2 cells thick, the room's inside
// spanning columns/rows 12..87 / 12..67.
cv::Mat Room(int dx = 0, int dy = 0) {
  cv::Mat m = cv::Mat::zeros(80, 100, CV_8U);
  cv::rectangle(m, cv::Point(10 + dx, 10 + dy), cv::Point(89 + dx, 69 + dy), 255, 2);
  return m;
}

cv::Mat Union(const cv::Mat& a, const cv::Mat& b) {
  return a | b;
}

TEST(OccupiedMask, MarksTheZeroPixelsOfARosImage) {
  cv::Mat ros(2, 3, CV_8U, cv::Scalar(254));
  ros.at<uchar>(0, 1) = 0;
  ros.at<uchar>(1, 2) = 205;
  const cv::Mat mask = OccupiedMask(ros);
  EXPECT_EQ(cv::countNonZero(mask), 1);
  EXPECT_NE(mask.at<uchar>(0, 1), 0);
}

TEST(OccupancyMetrics, AOneCellShiftIsStillPerfect) {
  const OccupancyMetrics m = ComputeOccupancyMetrics(Room(1, 0), Room());
  EXPECT_DOUBLE_EQ(m.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.recall, 1.0);
  EXPECT_EQ(m.truth_occupied_cells, cv::countNonZero(Room()));
}

TEST(OccupancyMetrics, StrayCellsLowerPrecisionAndMissingWallsLowerRecall) {
  cv::Mat truth = cv::Mat::zeros(20, 20, CV_8U);
  truth.row(5).setTo(255);  // 20 cells
  cv::Mat built = cv::Mat::zeros(20, 20, CV_8U);
  built.row(6).colRange(0, 10).setTo(255);  // 10 cells within 1 of the wall
  built.at<uchar>(15, 15) = 255;            // 1 stray cell
  const OccupancyMetrics m = ComputeOccupancyMetrics(built, truth);
  EXPECT_NEAR(m.precision, 10.0 / 11.0, 1e-12);
  // Truth cells 0..10 have a built cell in their 8-neighbourhood (10 via the diagonal).
  EXPECT_NEAR(m.recall, 11.0 / 20.0, 1e-12);
}

TEST(OccupancyMetrics, EmptyMapsAreNaN) {
  const cv::Mat z = cv::Mat::zeros(4, 4, CV_8U);
  const OccupancyMetrics m = ComputeOccupancyMetrics(z, z);
  EXPECT_TRUE(std::isnan(m.precision));
  EXPECT_TRUE(std::isnan(m.recall));
}

TEST(DoubledWall, TheRoomDrawnOnceScoresZero) {
  const DoubledWallMetrics m = ComputeDoubledWall(Room(), Room());
  EXPECT_GT(m.wall_cells_assessed, 200);
  EXPECT_EQ(m.doubled_wall_cells, 0);
  EXPECT_DOUBLE_EQ(m.doubled_wall_frac, 0.0);
}

TEST(DoubledWall, ARoomDrawnAgainShiftedByThirtyCentimetresScoresClearlyHigher) {
  // Six cells at 0.05 m: the second lap of a drifting robot. The vertical
  // walls are doubled; the horizontal ones slide along themselves.
  const DoubledWallMetrics once = ComputeDoubledWall(Room(), Room());
  const DoubledWallMetrics twice = ComputeDoubledWall(Union(Room(), Room(6, 0)), Room());
  EXPECT_GT(twice.doubled_wall_frac, 0.3);
  EXPECT_GT(twice.doubled_wall_frac, once.doubled_wall_frac + 0.3);
  // Shifted diagonally, every wall is doubled.
  const DoubledWallMetrics diagonal = ComputeDoubledWall(Union(Room(), Room(4, 4)), Room());
  EXPECT_GT(diagonal.doubled_wall_frac, 0.8);
}

TEST(DoubledWall, AThickOrSlightlyOffsetWallIsNotDoubled) {
  cv::Mat thick = Room();
  cv::dilate(thick, thick, cv::Mat::ones(3, 3, CV_8U));  // one cell thicker each side
  EXPECT_DOUBLE_EQ(ComputeDoubledWall(thick, Room()).doubled_wall_frac, 0.0);
  EXPECT_DOUBLE_EQ(ComputeDoubledWall(Room(1, 1), Room()).doubled_wall_frac, 0.0);
}

TEST(DoubledWall, AThickTruthWallSeenFromBothSidesIsNotDoubled) {
  // A 6-cell-thick wall (0.3 m); the built map has only its two faces.
  cv::Mat truth = cv::Mat::zeros(60, 60, CV_8U);
  truth.colRange(27, 33).setTo(255);
  cv::Mat built = cv::Mat::zeros(60, 60, CV_8U);
  built.col(27).setTo(255);
  built.col(32).setTo(255);
  EXPECT_DOUBLE_EQ(ComputeDoubledWall(built, truth).doubled_wall_frac, 0.0);
  // The same faces again, 5 cells to the right: doubled on the right side.
  cv::Mat shifted = built.clone();
  shifted.col(32 + 5).setTo(255);
  EXPECT_GT(ComputeDoubledWall(shifted, truth).doubled_wall_frac, 0.9);
}

TEST(DoubledWall, ASideWithRealStructureNearbyIsNotAssessed) {
  // Two parallel truth walls 4 cells apart: the gap between them cannot be
  // probed, the outer sides can.
  cv::Mat truth = cv::Mat::zeros(40, 40, CV_8U);
  truth.col(15).setTo(255);
  truth.col(20).setTo(255);
  const DoubledWallMetrics m = ComputeDoubledWall(truth, truth);
  EXPECT_GT(m.wall_cells_assessed, 0);
  EXPECT_EQ(m.doubled_wall_cells, 0);  // each wall is not the other's ghost
}

TEST(DoubledWallOptions, DefaultsAreValidAndBrokenFieldsAreNamed) {
  EXPECT_FALSE(DoubledWallOptions{}.Validate());
  const auto err = DoubledWallOptions{.min_offset_cells = 4, .max_offset_cells = 3}.Validate();
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("max_offset_cells"), std::string::npos);
}

}  // namespace
}  // namespace salsa::harness
