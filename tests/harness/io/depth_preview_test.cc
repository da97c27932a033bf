#include "harness/io/depth_preview.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "harness/io/colour_bar.h"

namespace salsa::harness {
namespace {

int Sum(const cv::Vec3b& p) {
  return p[0] + p[1] + p[2];
}

// 60 × 80: columns 0–19 at 1 m, 20–39 at 8 m, 40–49 inf, 50–59 NaN, 60–69 at
// 0 m (no depth), 70–79 at 25 m (beyond the range).
cv::Mat Depth() {
  cv::Mat d(60, 80, CV_32F);
  d.colRange(0, 20).setTo(1.0f);
  d.colRange(20, 40).setTo(8.0f);
  d.colRange(40, 50).setTo(std::numeric_limits<float>::infinity());
  d.colRange(50, 60).setTo(std::numeric_limits<float>::quiet_NaN());
  d.colRange(60, 70).setTo(0.0f);
  d.colRange(70, 80).setTo(25.0f);
  return d;
}

TEST(DepthPreview, IsEightBitColourWithTheDepthAtTheTopLeftAndABarBeside) {
  const cv::Mat p = DrawDepthPreview(Depth());
  EXPECT_EQ(p.type(), CV_8UC3);
  EXPECT_EQ(p.cols, 80 + kVerticalBarPanelPx);
  EXPECT_EQ(p.rows, kMinDepthPreviewHeightPx);  // a short image: the bar keeps its height
  const cv::Mat big = DrawDepthPreview(cv::Mat(300, 50, CV_32F, cv::Scalar(2.0f)));
  EXPECT_EQ(big.rows, 300);
}

TEST(DepthPreview, NoDepthIsBlackAndNearAndFarHaveDifferentColours) {
  const cv::Mat p = DrawDepthPreview(Depth());
  const cv::Vec3b near = p.at<cv::Vec3b>(30, 10), far = p.at<cv::Vec3b>(30, 30);
  EXPECT_EQ(p.at<cv::Vec3b>(30, 45), cv::Vec3b(0, 0, 0));  // inf
  EXPECT_EQ(p.at<cv::Vec3b>(30, 55), cv::Vec3b(0, 0, 0));  // NaN
  EXPECT_EQ(p.at<cv::Vec3b>(30, 65), cv::Vec3b(0, 0, 0));  // 0 m
  EXPECT_GT(Sum(near), 60);                                // a real colour, not "none"
  EXPECT_GT(Sum(far), 60);
  EXPECT_GT(cv::norm(cv::Vec3d(near) - cv::Vec3d(far)), 100.0);
  EXPECT_EQ(near, DepthPreviewColour(1.0f));
  EXPECT_EQ(far, DepthPreviewColour(8.0f));
  EXPECT_EQ(p.at<cv::Vec3b>(30, 75), DepthPreviewColour(float(kDepthPreviewMaxM)));  // saturates
  // TURBO: near is blue-ish, far red-ish.
  EXPECT_GT(near[0], near[2]);
  EXPECT_GT(far[2], far[0]);
}

TEST(DepthPreview, TheBarRunsFromTheFarColourAtTheTopToTheNearColourAtTheBottom) {
  const cv::Mat p = DrawDepthPreview(Depth());
  // The bar's column inside the panel: find the rows with the 10 m and 0 m colours.
  const int x = 80 + 18;
  int top = -1, bottom = -1;
  for (int y = 0; y < p.rows; ++y) {
    if (p.at<cv::Vec3b>(y, x) == DepthPreviewColour(float(kDepthPreviewMaxM)) && top < 0) top = y;
    if (p.at<cv::Vec3b>(y, x) == DepthPreviewColour(1e-3f)) bottom = y;
  }
  ASSERT_GE(top, 0);
  ASSERT_GE(bottom, 0);
  EXPECT_LT(top + 100, bottom);
  // Labels in metres right of the bar: dark text pixels there.
  int dark = 0;
  for (int y = top; y <= bottom; ++y)
    for (int c = x + 20; c < p.cols; ++c) dark += Sum(p.at<cv::Vec3b>(y, c)) < 200;
  EXPECT_GT(dark, 100);
}

TEST(DepthPreview, AnEmptyDepthGivesJustTheBar) {
  const cv::Mat p = DrawDepthPreview(cv::Mat());
  EXPECT_EQ(p.type(), CV_8UC3);
  EXPECT_EQ(p.cols, kVerticalBarPanelPx);
}

}  // namespace
}  // namespace salsa::harness
