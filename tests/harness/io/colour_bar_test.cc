#include "harness/io/colour_bar.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace salsa::harness {
namespace {

int DarkPixels(const cv::Mat& img) {
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(grey < 100);
}

TEST(ColourBar, GreyScaleRunsFromBlackAtLoToWhiteAtHi) {
  ColourScale s;
  s.lo = 0.0, s.hi = 360.0;
  EXPECT_EQ(ScaleColour(s, 0.0), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(ScaleColour(s, 360.0), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(ScaleColour(s, 180.0), cv::Vec3b(128, 128, 128));
  EXPECT_EQ(ScaleColour(s, 1000.0), cv::Vec3b(255, 255, 255));  // clamped
}

TEST(ColourBar, TickLabelsUseTheDecimalsTheTicksNeed) {
  ColourScale s;
  s.ticks = {0.0, 0.25, 0.5, 1.0};
  EXPECT_EQ(ScaleTickLabel(s, 0.25), "0.25");
  EXPECT_EQ(ScaleTickLabel(s, 1.0), "1.00");
  s.ticks = {0.0, 0.5, 1.0};
  EXPECT_EQ(ScaleTickLabel(s, 0.5), "0.5");
  s.ticks = {0.0, 128.0, 255.0};
  EXPECT_EQ(ScaleTickLabel(s, 128.0), "128");
}

TEST(ColourBar, TheHorizontalBarShowsTheScaleLeftToRightWithLabels) {
  ColourScale s;  // grey, 0 … 1
  const cv::Mat bar = HorizontalColourBar(s, 300, "uniformity");
  ASSERT_EQ(bar.type(), CV_8UC3);
  EXPECT_EQ(bar.cols, 300);
  EXPECT_EQ(bar.rows, kBarStripPx);
  const int y = 26;                                                        // inside the gradient
  EXPECT_LT(bar.at<cv::Vec3b>(y, 14)[0], 20);                              // lo: black
  EXPECT_GT(bar.at<cv::Vec3b>(y, 285)[0], 235);                            // hi: white
  EXPECT_GT(DarkPixels(bar(cv::Rect(0, 0, 300, 18))), 20);                 // caption
  EXPECT_GT(DarkPixels(bar(cv::Rect(0, 36, 300, kBarStripPx - 36))), 20);  // tick labels
  EXPECT_EQ(HorizontalColourBar(s, 50, "x").cols, kMinBarStripWidthPx);
  s.hue_band = true;
  EXPECT_EQ(HorizontalColourBar(s, 300, "hue").rows, kBarStripPx + kHueBandPx);
}

TEST(ColourBar, TheVerticalBarHasHiAtTheTop) {
  ColourScale s;
  s.colormap = cv::COLORMAP_TURBO;
  const cv::Mat bar = VerticalColourBar(s, 200, {"depth (m)"});
  EXPECT_EQ(bar.cols, kVerticalBarPanelPx);
  EXPECT_EQ(bar.rows, 200);
  int top = -1, bottom = -1;
  for (int y = 0; y < bar.rows; ++y) {
    if (bar.at<cv::Vec3b>(y, 18) == ScaleColour(s, 1.0) && top < 0) top = y;
    if (bar.at<cv::Vec3b>(y, 18) == ScaleColour(s, 0.0)) bottom = y;
  }
  ASSERT_GE(top, 0);
  EXPECT_GT(bottom, top + 100);
}

}  // namespace
}  // namespace salsa::harness
