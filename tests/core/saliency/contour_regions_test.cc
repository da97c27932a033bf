// FilledContours (paper §2.1, Fig. 2b) on grey and, with DetectorOptions::canny_colour, on
// the colour image: an outline between two colours of about the same grey closes only there.
#include "core/saliency/contour_regions.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace salsa::saliency {
namespace {

const cv::Rect kPoster(220, 140, 200, 180);

// A mauve wall with a blue rectangle on it; both BGR colours have grey 113 to within a level.
cv::Mat IsoluminantPoster() {
  cv::Mat bgr(480, 640, CV_8UC3, cv::Scalar(120, 105, 125));  // mauve: grey 112.7
  bgr(kPoster).setTo(cv::Scalar(210, 121, 60));               // blue: grey 112.8
  return bgr;
}

double Cover(const ContourRegions& r, const cv::Rect& box) {
  return cv::countNonZero(r.mask(box)) / static_cast<double>(box.area());
}

TEST(FilledContours, AnOutlineBetweenColoursOfOneGreyClosesOnlyOnTheColourImage) {
  const cv::Mat bgr = IsoluminantPoster();
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  ASSERT_LE(std::abs(grey.at<unsigned char>(0, 0) - grey.at<unsigned char>(kPoster.tl())), 1);

  DetectorOptions o;
  o.canny_colour = false;
  EXPECT_EQ(FilledContours(grey, bgr, o).count, 0);  // no grey edge
  o.canny_colour = true;
  const ContourRegions colour = FilledContours(grey, bgr, o);
  EXPECT_GE(colour.count, 1);
  EXPECT_GT(Cover(colour, kPoster), 0.95);
  EXPECT_EQ(FilledContours(grey, cv::Mat(), o).count, 0);  // no colour image: grey
}

TEST(FilledContours, AGreyEdgeGivesTheSameOutlineOnEitherImage) {
  cv::Mat grey(480, 640, CV_8U, cv::Scalar(200));
  grey(kPoster).setTo(60);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  DetectorOptions o;
  o.canny_colour = false;
  const ContourRegions from_grey = FilledContours(grey, bgr, o);
  o.canny_colour = true;
  const ContourRegions from_colour = FilledContours(grey, bgr, o);
  ASSERT_GE(from_grey.count, 1);
  EXPECT_EQ(from_colour.count, from_grey.count);
  EXPECT_EQ(cv::countNonZero(from_colour.mask != from_grey.mask), 0);
}

}  // namespace
}  // namespace salsa::saliency
