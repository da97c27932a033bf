#include "core/saliency/uniformity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace salsa::saliency {
namespace {

// Eq. 1 evaluated directly: the mean over the pixels p of K of exp(−d(G(u,v), G(p))² / 2σ²).
template <typename T>
double DirectUniformity(const cv::Mat& channel, const cv::Mat& mask, int value, double sigma,
                        bool circular, int bins) {
  double sum = 0.0;
  int n = 0;
  for (int r = 0; r < channel.rows; ++r) {
    for (int c = 0; c < channel.cols; ++c) {
      if (!mask.at<uchar>(r, c)) continue;
      double d = std::abs(value - static_cast<int>(channel.at<T>(r, c)));
      if (circular) d = HueDistanceDeg(value, channel.at<T>(r, c));
      sum += std::exp(-d * d / (2.0 * sigma * sigma));
      ++n;
    }
  }
  (void)bins;
  return n > 0 ? sum / n : 0.0;
}

TEST(UniformityLut, EqualsEquationOneOnRandomValueData) {
  cv::Mat val(23, 31, CV_8U), mask(23, 31, CV_8U);
  cv::randu(val, 0, 256);
  cv::randu(mask, 0, 2);
  const auto lut = UniformityLut(HistogramWeights(val, mask, kByteBins), 12.0, false);
  ASSERT_EQ(lut.size(), 256u);
  for (int g = 0; g < 256; g += 5) {
    EXPECT_NEAR(lut[g], DirectUniformity<uchar>(val, mask, g, 12.0, false, 256), 1e-6) << g;
  }
  // And per pixel, through ApplyLut.
  const cv::Mat u = ApplyLut(val, lut);
  for (int r = 0; r < val.rows; r += 3) {
    for (int c = 0; c < val.cols; c += 4) {
      EXPECT_NEAR(u.at<float>(r, c),
                  DirectUniformity<uchar>(val, mask, val.at<uchar>(r, c), 12.0, false, 256), 1e-6);
    }
  }
}

TEST(UniformityLut, EqualsEquationOneOnRandomHueDataWithCircularDistance) {
  cv::Mat hue(19, 27, CV_16U), mask(19, 27, CV_8U);
  cv::randu(hue, 0, 360);
  cv::randu(mask, 0, 2);
  const auto lut = UniformityLut(HistogramWeights(hue, mask, kHueBins), 8.0, true);
  ASSERT_EQ(lut.size(), 360u);
  for (int g = 0; g < 360; g += 7) {
    EXPECT_NEAR(lut[g], DirectUniformity<uint16_t>(hue, mask, g, 8.0, true, 360), 1e-6) << g;
  }
}

TEST(UniformityLut, HueNearThreeSixtyIsSimilarToHueNearZero) {
  std::vector<double> w(kHueBins, 0.0);
  w[5] = 1.0;  // every candidate pixel has hue 5°
  const auto lut = UniformityLut(w, 8.0, true);
  EXPECT_NEAR(lut[355], std::exp(-100.0 / 128.0), 1e-6);  // 10° away across 0°/360°
  EXPECT_NEAR(lut[355], lut[15], 1e-6);
  EXPECT_LT(lut[185], 1e-6);
  const auto linear = UniformityLut(w, 8.0, false);
  EXPECT_LT(linear[355], 1e-6);  // without wrap-around it would be 350 away
}

TEST(UniformityLut, EmptySetGivesZeroAndNormalisingKeepsIt) {
  auto lut = UniformityLut(std::vector<double>(256, 0.0), 12.0, false);
  NormaliseByMax(lut);
  for (float v : lut) EXPECT_EQ(v, 0.0f);
}

HsvImage TwoColourImage(cv::Mat& feature_mask, int min_saturation_for_hue = 30) {
  // Left half: orange "feature"; right half: blue-grey "background".
  cv::Mat bgr(20, 40, CV_8UC3, cv::Scalar(200, 180, 170));
  bgr(cv::Rect(0, 0, 20, 20)).setTo(cv::Scalar(0, 128, 255));
  feature_mask = cv::Mat::zeros(bgr.size(), CV_8U);
  feature_mask(cv::Rect(0, 0, 20, 20)).setTo(255);
  return ToHsv(bgr, min_saturation_for_hue);
}

TEST(ComputeUniformity, IsHighOnFeatureColoursAndZeroOnBackgroundColours) {
  cv::Mat fmask;
  const HsvImage hsv = TwoColourImage(fmask);
  const UniformityMaps u = ComputeUniformity(hsv, fmask, DetectorOptions{}, true);
  EXPECT_FLOAT_EQ(u.combined.at<float>(10, 5), 1.0f);
  EXPECT_FLOAT_EQ(u.combined.at<float>(10, 30), 0.0f);
  double lo, hi;
  cv::minMaxLoc(u.combined, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_FLOAT_EQ(u.feature[kHue].at<float>(10, 5), 1.0f);
  EXPECT_FLOAT_EQ(u.background[kVal].at<float>(10, 30), 1.0f);
}

TEST(ComputeUniformity, HueUndefinedPixelsGetNoHueUniformity) {
  cv::Mat fmask;
  const HsvImage hsv = TwoColourImage(fmask, 100);  // the background (S = 38) has no hue
  ASSERT_EQ(hsv.hue_defined.at<uchar>(10, 30), 0);
  ASSERT_EQ(hsv.hue_defined.at<uchar>(10, 5), 255);
  const UniformityMaps u = ComputeUniformity(hsv, fmask, DetectorOptions{}, true);
  EXPECT_FLOAT_EQ(u.feature[kHue].at<float>(10, 30), 0.0f);
  EXPECT_FLOAT_EQ(u.background[kHue].at<float>(10, 30), 0.0f);
  // The background has no defined hue, so its hue LUT is all zero.
  EXPECT_FLOAT_EQ(u.background[kHue].at<float>(10, 5), 0.0f);
}

TEST(ComputeUniformity, ChannelMapsOnlyWhenAsked) {
  cv::Mat fmask;
  const HsvImage hsv = TwoColourImage(fmask);
  const UniformityMaps u = ComputeUniformity(hsv, fmask, DetectorOptions{}, false);
  EXPECT_FALSE(u.combined.empty());
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(u.feature[c].empty());
    EXPECT_TRUE(u.background[c].empty());
  }
}

TEST(ComputeUniformity, FeaturesCamouflagedInBackgroundColoursCancelOut) {
  // Feature and background share the same colour: Eq. 3 subtracts them to zero.
  cv::Mat bgr(20, 40, CV_8UC3, cv::Scalar(40, 160, 90));
  cv::Mat fmask = cv::Mat::zeros(bgr.size(), CV_8U);
  fmask(cv::Rect(0, 0, 10, 20)).setTo(255);
  const UniformityMaps u = ComputeUniformity(ToHsv(bgr, 30), fmask, DetectorOptions{}, false);
  EXPECT_EQ(cv::countNonZero(u.combined), 0);
}

}  // namespace
}  // namespace salsa::saliency

namespace salsa::saliency {
namespace {

TEST(ComputeUniformity, ChannelMapsEqualEquationOneOverTheirMaximumOnRandomData) {
  cv::Mat bgr(36, 48, CV_8UC3), fmask(36, 48, CV_8U);
  cv::randu(bgr, 0, 256);
  cv::randu(fmask, 0, 2);
  fmask *= 255;
  const DetectorOptions o;
  const HsvImage hsv = ToHsv(bgr, o.min_saturation_for_hue);
  const UniformityMaps u = ComputeUniformity(hsv, fmask, o, true);
  const cv::Mat bmask = fmask == 0;
  const cv::Mat fhue = fmask & hsv.hue_defined, bhue = bmask & hsv.hue_defined;
  auto check = [&](const cv::Mat& map, const cv::Mat& channel, const cv::Mat& mask, double sigma,
                   bool circular, int bins, const cv::Mat& valid) {
    auto lut = UniformityLut(HistogramWeights(channel, mask, bins), sigma, circular);
    NormaliseByMax(lut);
    EXPECT_LT(cv::norm(map, ApplyLut(channel, lut, valid), cv::NORM_INF), 1e-6);
  };
  check(u.feature[kHue], hsv.hue_deg, fhue, o.sigma_hue_deg, true, kHueBins, hsv.hue_defined);
  check(u.background[kHue], hsv.hue_deg, bhue, o.sigma_hue_deg, true, kHueBins, hsv.hue_defined);
  check(u.feature[kSat], hsv.sat, fmask, o.sigma_sat, false, kByteBins, cv::Mat());
  check(u.background[kSat], hsv.sat, bmask, o.sigma_sat, false, kByteBins, cv::Mat());
  check(u.feature[kVal], hsv.val, fmask, o.sigma_val, false, kByteBins, cv::Mat());
  check(u.background[kVal], hsv.val, bmask, o.sigma_val, false, kByteBins, cv::Mat());
  // Eq. 3 from the six maps.
  cv::Mat sum = (u.feature[kHue] - u.background[kHue]) + (u.feature[kSat] - u.background[kSat]) +
                (u.feature[kVal] - u.background[kVal]);
  sum = cv::max(sum, 0.0);
  double mx;
  cv::minMaxLoc(sum, nullptr, &mx);
  ASSERT_GT(mx, 0.0);
  EXPECT_LT(cv::norm(sum / mx, u.combined, cv::NORM_INF), 1e-5);
}

}  // namespace
}  // namespace salsa::saliency
