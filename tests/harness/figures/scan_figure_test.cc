#include "harness/figures/scan_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/figures/figure_style.h"
#include "tests/harness/figures/figure_test_util.h"

namespace salsa::harness {
namespace {

using testing::Near;

// A 6 m × 4 m room at 0.1 m cells with its origin at (-1, -1): walls on the
// border; the robot at (2, 1) facing +y; two returns on the top wall.
ScanFigureInput Room() {
  ScanFigureInput in;
  in.grid = cv::Mat(40, 60, CV_8U, cv::Scalar(254));
  cv::rectangle(in.grid, cv::Rect(0, 0, 60, 40), cv::Scalar(0), 1);
  in.cell_m = 0.1;
  in.origin_x_m = -1.0, in.origin_y_m = -1.0;
  in.robot = {2.0, 1.0, M_PI / 2};
  in.exact_returns_m = {{2.0, 2.95}};
  in.noisy_returns_m = {{1.0, 2.9}};
  in.title = "scan";
  return in;
}

cv::Vec3b At(const cv::Mat& img, const cv::Point2d& p) {
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
}

int DarkPixels(const cv::Mat& img, const cv::Rect& r) {
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      if (p[0] + p[1] + p[2] < 3 * 120) ++n;
    }
  return n;
}

TEST(ScanFigure, TheGridFillsTheMapAtTheScaleAndNorthIsUp) {
  const ScanFigureInput in = Room();
  const ScanFigureLayout L = LayoutScanFigure(in);
  EXPECT_EQ(L.frame.rect.size(), cv::Size(240, 160));  // 6 m × 4 m at 40 px/m
  EXPECT_EQ(L.frame.rect.x, figure::kAxisLeftPx);
  const cv::Mat img = DrawScanFigure(in);
  testing::MaybeDump(img, "scan_figure_room");
  ASSERT_EQ(img.size(), L.image_size);
  EXPECT_TRUE(Near(At(img, L.frame.ToPixel({-0.95, 1.55})), figure::kBlack, 40));  // left wall
  EXPECT_TRUE(Near(At(img, L.frame.ToPixel({0.55, 1.55})), figure::kWhite,
                   10));  // free, off the grid lines
}

TEST(ScanFigure, ReturnsAndTheRobotAreDrawnWhereTheyAre) {
  const ScanFigureInput in = Room();
  const ScanFigureLayout L = LayoutScanFigure(in);
  const cv::Mat img = DrawScanFigure(in);
  EXPECT_TRUE(Near(At(img, L.frame.ToPixel({2.0, 2.95})), kScanExact, 60));
  EXPECT_TRUE(Near(At(img, L.frame.ToPixel({1.0, 2.9})), kScanNoisy, 60));
  // The heading line runs +y from the robot: 0.3 m above it is robot-coloured.
  EXPECT_TRUE(Near(At(img, L.frame.ToPixel({2.0, 1.3})), kScanRobot, 60));
  EXPECT_FALSE(Near(At(img, L.frame.ToPixel({2.3, 1.0})), kScanRobot, 60));
}

TEST(ScanFigure, HasAxesTheOriginAndALegendNamingTheColours) {
  const ScanFigureInput in = Room();
  const ScanFigureLayout L = LayoutScanFigure(in);
  const cv::Mat img = DrawScanFigure(in);
  const cv::Rect& m = L.frame.rect;
  EXPECT_GT(DarkPixels(img, {m.x, m.y + m.height, m.width, figure::kAxisBottomPx}), 100);
  EXPECT_GT(DarkPixels(img, {0, m.y, figure::kAxisLeftPx, m.height}), 100);
  EXPECT_TRUE(Near(At(img, L.frame.ToPixel({0.0, 0.0})), figure::kOrigin, 60));
  // The legend right of the map holds a red and a green swatch.
  const cv::Rect panel(m.x + m.width + 5, m.y, img.cols - m.x - m.width - 5, img.rows - m.y);
  int red = 0, green = 0;
  for (int y = panel.y; y < panel.y + panel.height; ++y)
    for (int x = panel.x; x < panel.x + panel.width; ++x) {
      red += Near(img.at<cv::Vec3b>(y, x), kScanNoisy, 30);
      green += Near(img.at<cv::Vec3b>(y, x), kScanExact, 30);
    }
  EXPECT_GT(red, 3);
  EXPECT_GT(green, 3);
}

TEST(ScanFigure, NoGridStillGivesAMapAroundTheRobot) {
  ScanFigureInput in = Room();
  in.grid.release();
  const ScanFigureLayout L = LayoutScanFigure(in);
  EXPECT_EQ(L.frame.rect.size(), cv::Size(80, 80));
  EXPECT_EQ(DrawScanFigure(in).size(), L.image_size);
}

}  // namespace
}  // namespace salsa::harness
