// The saliency map and its ablation sources (DetectorOptions::saliency_source).
#include "core/saliency/saliency_map.h"

#include <gtest/gtest.h>

#include "core/saliency/candidates.h"
#include "tests/core/saliency/synthetic_scene.h"

namespace salsa::saliency {
namespace {

cv::Mat Normalised(const cv::Mat& m) {
  double mx = 0;
  cv::minMaxLoc(m, nullptr, &mx);
  return mx > 0 ? cv::Mat(m * (1.0 / mx)) : m.clone();
}

double MaxDiff(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_INF);
}

class SaliencySourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = testing::MakeSyntheticRoom();
    cv::Mat grey;
    cv::cvtColor(scene_.bgr, grey, cv::COLOR_BGR2GRAY);
    mask_ = ComputeCandidates(grey, DetectorOptions{}).feature_mask;
  }
  cv::Mat Map(SaliencySource source, DetectionDebug* debug = nullptr) {
    DetectorOptions o;
    o.saliency_source = source;
    return ComputeSaliencyMap(scene_.bgr, mask_, o, nullptr, debug);
  }
  testing::SyntheticScene scene_;
  cv::Mat mask_;
};

TEST_F(SaliencySourceTest, ThePapersMapIsTheNormalisedProduct) {
  DetectionDebug debug;
  const cv::Mat s = Map(SaliencySource::kPaper, &debug);
  EXPECT_LT(MaxDiff(s, Normalised(debug.uniformity_combined.mul(debug.entropy_combined))), 1e-6);
  EXPECT_EQ(DetectorOptions::Paper().saliency_source, SaliencySource::kPaper);
  EXPECT_EQ(DetectorOptions{}.saliency_source, SaliencySource::kPaper);
}

TEST_F(SaliencySourceTest, OneMapAloneIsThatMapNormalised) {
  DetectionDebug debug;
  const cv::Mat u = Map(SaliencySource::kUniformity, &debug);
  EXPECT_LT(MaxDiff(u, Normalised(debug.uniformity_combined)), 1e-6);
  const cv::Mat e = Map(SaliencySource::kEntropy, &debug);
  EXPECT_LT(MaxDiff(e, Normalised(debug.entropy_combined)), 1e-6);
  EXPECT_GT(MaxDiff(u, e), 0.1);  // they are different maps
}

TEST_F(SaliencySourceTest, OpenCvMethodsGiveAFullSizeMapInZeroOne) {
  for (SaliencySource src : {SaliencySource::kSpectralResidual, SaliencySource::kFineGrained}) {
    const cv::Mat m = Map(src);
    ASSERT_EQ(m.size(), scene_.bgr.size());
    ASSERT_EQ(m.type(), CV_32F);
    double lo = 0, hi = 0;
    cv::minMaxLoc(m, &lo, &hi);
    EXPECT_GE(lo, 0.0);
    EXPECT_NEAR(hi, 1.0, 1e-6);
    EXPECT_LT(MaxDiff(m, OpenCvSaliencyMap(scene_.bgr, src)), 1e-6);
  }
  // A flat image: whatever the method makes of it, a finite map in [0, 1].
  const cv::Mat flat(48, 64, CV_8UC3, cv::Scalar(90, 120, 150));
  for (SaliencySource src : {SaliencySource::kSpectralResidual, SaliencySource::kFineGrained}) {
    const cv::Mat m = OpenCvSaliencyMap(flat, src);
    ASSERT_EQ(m.size(), flat.size());
    EXPECT_TRUE(cv::checkRange(m, true, nullptr, 0.0, 1.0 + 1e-6));
  }
}

}  // namespace
}  // namespace salsa::saliency
