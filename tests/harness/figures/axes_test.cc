#include "harness/figures/axes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/figures/figure_style.h"
#include "tests/harness/figures/figure_test_util.h"

namespace salsa::harness::figure {
namespace {

// A 6 m × 4 m map at 50 px/m, world x in [-1, 5], y in [-1, 3], with the
// axis margins around it.
MapFrame Frame() {
  MapFrame f;
  f.rect = {kAxisLeftPx, 20, 300, 200};
  f.min_x_m = -1.0, f.max_y_m = 3.0, f.px_per_m = 50.0;
  return f;
}

cv::Mat Canvas(const MapFrame& f) {
  return cv::Mat(f.rect.y + f.rect.height + kAxisBottomPx, f.rect.x + f.rect.width + 20, CV_8UC3,
                 kWhite);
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

TEST(MapAxes, FrameMapsTheExtentAndTicksAreWholeMetres) {
  const MapFrame f = Frame();
  EXPECT_DOUBLE_EQ(f.MaxXM(), 5.0);
  EXPECT_DOUBLE_EQ(f.MinYM(), -1.0);
  const cv::Point2d o = f.ToPixel({0.0, 0.0});
  EXPECT_DOUBLE_EQ(o.x, f.rect.x + 50.0 - 0.5);
  EXPECT_DOUBLE_EQ(o.y, f.rect.y + 150.0 - 0.5);
  const Ticks xt = XTicks(f);
  EXPECT_DOUBLE_EQ(xt.step, 1.0);
  EXPECT_DOUBLE_EQ(xt.values.front(), -1.0);
  EXPECT_DOUBLE_EQ(xt.values.back(), 5.0);
  EXPECT_DOUBLE_EQ(YTicks(f).step, 1.0);
}

TEST(MapAxes, TickLabelsAndTicksAreDrawnInTheMarginsOnly) {
  const MapFrame f = Frame();
  cv::Mat img = Canvas(f);
  DrawMapAxes(img, f);
  testing::MaybeDump(img, "axes_alone");
  const cv::Rect below(f.rect.x, f.rect.y + f.rect.height, f.rect.width, kAxisBottomPx);
  const cv::Rect left(0, f.rect.y, kAxisLeftPx, f.rect.height);
  EXPECT_GT(DarkPixels(img, below), 100);  // "-1" … "5" and "x (m)"
  EXPECT_GT(DarkPixels(img, left), 100);   // "-1" … "3" and "y (m)"
  EXPECT_EQ(DarkPixels(img, f.rect), 0);   // nothing over the map
  // A tick mark just below the map at every x tick.
  for (double t : XTicks(f).values) {
    const int u = static_cast<int>(std::lround(f.ToPixel({t, 0.0}).x));
    EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(f.rect.y + f.rect.height + 2, u), kBlack, 60)) << t;
  }
  for (double t : YTicks(f).values) {
    const int v = static_cast<int>(std::lround(f.ToPixel({0.0, t}).y));
    EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(v, f.rect.x - 3), kBlack, 60)) << t;
  }
}

TEST(MapAxes, GridLinesAreLightAndLieOnTheTicks) {
  const MapFrame f = Frame();
  cv::Mat img = Canvas(f);
  DrawAxisGridLines(img, f);
  const int u = static_cast<int>(std::lround(f.ToPixel({2.0, 0.0}).x));
  const cv::Vec3b on = img.at<cv::Vec3b>(f.rect.y + 37, u);
  EXPECT_LT(on[0], 250);  // visible
  EXPECT_GT(on[0], 170);  // but light: the cells under it stay readable
  EXPECT_EQ(img.at<cv::Vec3b>(f.rect.y + 37, u + 20), cv::Vec3b(255, 255, 255));  // between ticks
}

TEST(MapAxes, TheOriginMarkerIsAtTheOriginOnlyWhenItIsInside) {
  MapFrame f = Frame();
  cv::Mat img = Canvas(f);
  ASSERT_TRUE(DrawOriginMarker(img, f));
  testing::MaybeDump(img, "axes_origin");
  const cv::Point2d o = f.ToPixel({0.0, 0.0});
  const int x = static_cast<int>(std::lround(o.x)), y = static_cast<int>(std::lround(o.y));
  EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(y, x), kOrigin, 60));
  EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(y, x + 7), kOrigin, 60));  // the crosshair's arms
  EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(y - 7, x), kOrigin, 60));
  EXPECT_TRUE(OriginMarkerBounds(f).contains({x, y}));

  f.min_x_m = 1.0;  // (0, 0) now left of the map
  cv::Mat none = Canvas(f);
  EXPECT_FALSE(DrawOriginMarker(none, f));
  EXPECT_TRUE(OriginMarkerBounds(f).empty());
  EXPECT_EQ(cv::countNonZero(none.reshape(1) != 255), 0);
}

}  // namespace
}  // namespace salsa::harness::figure
