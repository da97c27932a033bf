#include "core/stereo/right_features.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/stereo/stereo_measurer.h"
#include "sim/random.h"

namespace salsa::stereo {
namespace {

// A grey image full of random rectangles and discs: plenty of SIFT corners.
cv::Mat Texture(std::uint64_t seed) {
  sim::GaussianStream rng(seed);
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(128));
  for (int i = 0; i < 400; ++i) {
    const cv::Point c(static_cast<int>(640 * rng.Uniform01()),
                      static_cast<int>(480 * rng.Uniform01()));
    const int r = 3 + static_cast<int>(12 * rng.Uniform01());
    const cv::Scalar grey(255 * rng.Uniform01());
    if (i % 2)
      cv::circle(img, c, r, grey, cv::FILLED, cv::LINE_AA);
    else
      cv::rectangle(img, c, c + cv::Point(r, r + 3), grey, cv::FILLED, cv::LINE_AA);
  }
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
  return img;
}

// The right view of a fronto-parallel textured plane: the left image shifted
// left by `disparity_px`.
cv::Mat ShiftLeft(const cv::Mat& left, double disparity_px) {
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, -disparity_px, 0, 1, 0);
  cv::Mat right;
  cv::warpAffine(left, right, M, left.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(128));
  return right;
}

TEST(ComputeRightFeatures, GivesOne128FloatRowPerKeypoint) {
  const RightFeatures f = ComputeRightFeatures(Texture(1));
  ASSERT_GT(f.keypoints.size(), 100u);
  EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.keypoints.size()));
  EXPECT_EQ(f.descriptors.cols, 128);
  EXPECT_EQ(f.descriptors.type(), CV_32F);

  features::SiftOptions few;
  few.nfeatures = 50;
  EXPECT_LE(ComputeRightFeatures(Texture(1), few).keypoints.size(), 60u);  // ties may add a few

  const RightFeatures none = ComputeRightFeatures(cv::Mat(100, 100, CV_8UC1, cv::Scalar(90)));
  EXPECT_TRUE(none.keypoints.empty());
  EXPECT_EQ(none.descriptors.rows, 0);
}

TEST(StereoMeasurer, MeasuresTheDepthOfAShiftedTexturedPlaneWithRealSift) {
  const cv::Mat left = Texture(2);
  const double disparity_px = 20.5;
  const RightFeatures l = ComputeRightFeatures(left);
  const RightFeatures r = ComputeRightFeatures(ShiftLeft(left, disparity_px));
  FeatureKeypoints feature;
  feature.feature_index = 0;
  for (size_t i = 0; i < l.keypoints.size(); ++i) {
    const cv::Point2f& p = l.keypoints[i].pt;
    if (p.x > 200 && p.x < 440 && p.y > 150 && p.y < 330) {
      feature.keypoints.push_back(l.keypoints[i]);
      feature.descriptors.push_back(l.descriptors.row(static_cast<int>(i)));
    }
  }
  ASSERT_GT(feature.keypoints.size(), 20u);
  const StereoRig rig;
  const StereoResult result = StereoMeasurer(rig, StereoOptions{}).Measure({feature}, r);
  ASSERT_EQ(result.features[0].status, StereoStatus::kOk);
  EXPECT_GE(result.features[0].num_matches, 0.5 * feature.keypoints.size());
  const double Z = rig.fx * rig.baseline_m / disparity_px;
  EXPECT_NEAR(result.features[0].observation->point_camera_m.z(), Z, 0.01 * Z);
}

}  // namespace
}  // namespace salsa::stereo

namespace salsa::stereo {
namespace {

TEST(RightSearchRegion, CoversTheBoxesAndTheirDisparityReachClipped) {
  const cv::Size image(640, 480);
  EXPECT_TRUE(RightSearchRegion({}, image, 100).empty());
  const cv::Rect r = RightSearchRegion({{300, 100, 50, 40}, {400, 200, 20, 20}}, image, 100, 10);
  EXPECT_EQ(r, cv::Rect(190, 90, 240, 140));
  EXPECT_EQ(RightSearchRegion({{10, 10, 20, 20}}, image, 100, 10), cv::Rect(0, 0, 40, 40));
}

TEST(ComputeRightFeatures, InARegionGivesFullImageKeypointsInsideIt) {
  const cv::Mat img = Texture(3);
  const cv::Rect region(200, 120, 240, 200);
  const RightFeatures part = ComputeRightFeatures(img, region);
  ASSERT_GT(part.keypoints.size(), 20u);
  EXPECT_EQ(part.descriptors.rows, static_cast<int>(part.keypoints.size()));
  const RightFeatures whole = ComputeRightFeatures(img);
  int found_in_whole = 0;
  for (const auto& k : part.keypoints) {
    EXPECT_TRUE(region.contains(cv::Point(static_cast<int>(k.pt.x), static_cast<int>(k.pt.y))))
        << k.pt;
    for (const auto& w : whole.keypoints) {
      if (cv::norm(w.pt - k.pt) < 0.5) {
        ++found_in_whole;
        break;
      }
    }
  }
  // Away from the region's edges the keypoints are those of the whole image.
  EXPECT_GT(found_in_whole, static_cast<int>(part.keypoints.size()) / 2);
  EXPECT_TRUE(ComputeRightFeatures(img, cv::Rect()).keypoints.empty());
}

}  // namespace
}  // namespace salsa::stereo
