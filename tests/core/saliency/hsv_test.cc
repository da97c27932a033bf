#include "core/saliency/hsv.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace salsa::saliency {
namespace {

TEST(HueDistance, WrapsAcrossZeroDegrees) {
  EXPECT_DOUBLE_EQ(HueDistanceDeg(355.0, 5.0), 10.0);
  EXPECT_DOUBLE_EQ(HueDistanceDeg(5.0, 355.0), 10.0);
  EXPECT_DOUBLE_EQ(HueDistanceDeg(0.0, 180.0), 180.0);
  EXPECT_DOUBLE_EQ(HueDistanceDeg(90.0, 100.0), 10.0);
  EXPECT_DOUBLE_EQ(HueDistanceDeg(720.0 + 10.0, 350.0), 20.0);
  EXPECT_DOUBLE_EQ(HueDistanceDeg(-10.0, 10.0), 20.0);
}

TEST(ToHsv, MatchesOpenCvFloatConversionInDegrees) {
  cv::Mat bgr(64, 64, CV_8UC3);
  cv::randu(bgr, 0, 256);
  const HsvImage hsv = ToHsv(bgr, 0);
  cv::Mat f, ref;
  bgr.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::cvtColor(f, ref, cv::COLOR_BGR2HSV);  // H in [0, 360), S and V in [0, 1]
  for (int r = 0; r < bgr.rows; ++r) {
    for (int c = 0; c < bgr.cols; ++c) {
      const cv::Vec3f e = ref.at<cv::Vec3f>(r, c);
      EXPECT_NEAR(hsv.val.at<uchar>(r, c), e[2] * 255.0, 0.51);
      EXPECT_NEAR(hsv.sat.at<uchar>(r, c), e[1] * 255.0, 0.51);
      if (hsv.hue_defined.at<uchar>(r, c)) {
        EXPECT_LE(HueDistanceDeg(hsv.hue_deg.at<uint16_t>(r, c), e[0]), 0.51) << r << "," << c;
        EXPECT_LT(hsv.hue_deg.at<uint16_t>(r, c), 360);
      }
    }
  }
}

TEST(ToHsv, PrimaryColoursHaveTheirHue) {
  cv::Mat bgr(1, 4, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = {0, 0, 255};   // red
  bgr.at<cv::Vec3b>(0, 1) = {0, 255, 0};   // green
  bgr.at<cv::Vec3b>(0, 2) = {255, 0, 0};   // blue
  bgr.at<cv::Vec3b>(0, 3) = {10, 0, 255};  // red, slightly blue: just below 360
  const HsvImage hsv = ToHsv(bgr, 30);
  EXPECT_EQ(hsv.hue_deg.at<uint16_t>(0, 0), 0);
  EXPECT_EQ(hsv.hue_deg.at<uint16_t>(0, 1), 120);
  EXPECT_EQ(hsv.hue_deg.at<uint16_t>(0, 2), 240);
  EXPECT_EQ(hsv.hue_deg.at<uint16_t>(0, 3), 358);
}

TEST(ToHsv, LowSaturationLeavesHueUndefined) {
  cv::Mat bgr(1, 3, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = {128, 128, 128};  // grey
  bgr.at<cv::Vec3b>(0, 1) = {120, 128, 130};  // almost grey: S = 19
  bgr.at<cv::Vec3b>(0, 2) = {0, 128, 255};    // orange
  const HsvImage hsv = ToHsv(bgr, 30);
  EXPECT_EQ(hsv.hue_defined.at<uchar>(0, 0), 0);
  EXPECT_EQ(hsv.hue_defined.at<uchar>(0, 1), 0);
  EXPECT_EQ(hsv.hue_defined.at<uchar>(0, 2), 255);
  EXPECT_EQ(hsv.hue_deg.at<uint16_t>(0, 1), 0);
}

TEST(ToHsv, ParallelAndSerialAgree) {
  cv::Mat bgr(97, 131, CV_8UC3);
  cv::randu(bgr, 0, 256);
  const HsvImage a = ToHsv(bgr, 30, true), b = ToHsv(bgr, 30, false);
  EXPECT_EQ(cv::countNonZero(a.hue_deg != b.hue_deg), 0);
  EXPECT_EQ(cv::countNonZero(a.sat != b.sat), 0);
  EXPECT_EQ(cv::countNonZero(a.val != b.val), 0);
}

}  // namespace
}  // namespace salsa::saliency
