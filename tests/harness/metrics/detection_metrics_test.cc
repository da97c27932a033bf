#include "harness/metrics/detection_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace salsa::harness {
namespace {

// 640x480 frame: object 0 a 100x100 poster, object 1 a 30x30 picture (too
// small for recall), a wall (-2) along the bottom, nothing (-1) elsewhere.
cv::Mat ObjectIds() {
  cv::Mat ids(480, 640, CV_32S, cv::Scalar(-1));
  ids(cv::Rect(100, 100, 100, 100)).setTo(0);
  ids(cv::Rect(400, 100, 30, 30)).setTo(1);
  ids(cv::Rect(0, 400, 640, 80)).setTo(-2);
  return ids;
}

cv::Mat Mask(const cv::Rect& r) {
  cv::Mat m = cv::Mat::zeros(480, 640, CV_8U);
  m(r).setTo(255);
  return m;
}

TEST(ScaledMinArea, ScalesWithImageArea) {
  EXPECT_DOUBLE_EQ(ScaledMinArea({640, 480}, 1500.0), 1500.0);
  EXPECT_DOUBLE_EQ(ScaledMinArea({320, 240}, 1500.0), 375.0);
}

TEST(MatchFeature, NeedsHalfItsPixelsOnOneObject) {
  const cv::Mat ids = ObjectIds();
  // 60x40 box, 40x40 on the poster: 2/3 on object 0.
  const FeatureMatch a = MatchFeature(Mask({160, 120, 60, 40}), ids, 0.5);
  EXPECT_EQ(a.object, 0);
  EXPECT_NEAR(a.overlap_frac, 2.0 / 3.0, 1e-12);
  EXPECT_TRUE(a.true_positive);
  // 100x40 box, 20x40 on the poster: 1/5 — the object is named, the feature is false.
  const FeatureMatch b = MatchFeature(Mask({180, 120, 100, 40}), ids, 0.5);
  EXPECT_EQ(b.object, 0);
  EXPECT_FALSE(b.true_positive);
  // On the wall only: no object.
  const FeatureMatch c = MatchFeature(Mask({10, 410, 50, 50}), ids, 0.5);
  EXPECT_EQ(c.object, -1);
  EXPECT_FALSE(c.true_positive);
}

TEST(DetectionAccumulator, PrecisionRecallAndFeaturesPerFrameOverFrames) {
  DetectionAccumulator acc;
  const cv::Mat ids = ObjectIds();
  const std::map<int, double> inside = {{0, 1.0}, {1, 1.0}};
  // Frame 1: one feature on the poster, one on the small picture, one on the wall.
  const FrameDetection f1 = acc.AddFrame(
      {Mask({110, 110, 50, 50}), Mask({400, 100, 20, 20}), Mask({10, 410, 50, 50})}, ids, inside);
  EXPECT_EQ(f1.eligible_objects, std::vector<int>{0});  // object 1 is 900 px < 1500
  EXPECT_EQ(f1.detected_objects, std::vector<int>{0});
  ASSERT_EQ(f1.features.size(), 3u);
  EXPECT_TRUE(f1.features[1].true_positive);  // counts for precision all the same
  // Frame 2: nothing detected.
  acc.AddFrame({}, ids, inside);
  const DetectionMetrics m = acc.Result();
  EXPECT_EQ(m.frames, 2);
  EXPECT_NEAR(m.detection_precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.detection_recall, 0.5, 1e-12);
  EXPECT_NEAR(m.features_per_frame, 1.5, 1e-12);
  ASSERT_EQ(m.per_object.count(0), 1u);
  EXPECT_EQ(m.per_object.at(0).frames_eligible, 2);
  EXPECT_NEAR(m.per_object.at(0).recall, 0.5, 1e-12);
  EXPECT_EQ(m.per_object.count(1), 0u);
}

TEST(DetectionAccumulator, AnObjectMostlyOutsideTheImageDoesNotCountForRecall) {
  DetectionAccumulator acc;
  const FrameDetection f = acc.AddFrame({}, ObjectIds(), {{0, 0.4}, {1, 1.0}});
  EXPECT_TRUE(f.eligible_objects.empty());
  EXPECT_TRUE(std::isnan(acc.Result().detection_recall));
  EXPECT_TRUE(std::isnan(acc.Result().detection_precision));
}

TEST(DetectionAccumulator, AVisibleObjectWithoutAnInsideFractionIsAnError) {
  DetectionAccumulator acc;
  EXPECT_THROW(acc.AddFrame({}, ObjectIds(), {{0, 1.0}}), std::invalid_argument);
}

TEST(DetectionAccumulator, CountsTheCandidateFunnel) {
  DetectionAccumulator acc;
  const cv::Mat ids = ObjectIds();
  acc.AddCandidates({Mask({110, 110, 50, 50}), Mask({120, 150, 40, 40}), Mask({300, 300, 40, 40}),
                     Mask({10, 410, 40, 40})},
                    {true, false, false, true}, ids);
  const DetectionMetrics m = acc.Result();
  EXPECT_EQ(m.candidates, 4);
  EXPECT_EQ(m.candidates_kept, 2);
  EXPECT_EQ(m.candidates_rejected, 2);
  EXPECT_EQ(m.kept_true_features, 1);
  EXPECT_EQ(m.rejected_true_features, 1);
}

// Frames scored one by one and added (what a run and its front-end cache do)
// give the same sums as frames scored into one accumulator.
TEST(DetectionAccumulator, AddingPerFrameSumsEqualsScoringTogether) {
  const cv::Mat ids = ObjectIds();
  const std::map<int, double> inside = {{0, 1.0}, {1, 1.0}};
  const std::vector<std::vector<cv::Mat>> frames = {
      {Mask({110, 110, 50, 50}), Mask({10, 410, 50, 50})}, {}, {Mask({120, 120, 60, 60})}};
  DetectionAccumulator together, added;
  for (const auto& f : frames) {
    together.AddFrame(f, ids, inside);
    together.AddCandidates(f, std::vector<bool>(f.size(), true), ids);
    DetectionAccumulator one;
    one.AddFrame(f, ids, inside);
    one.AddCandidates(f, std::vector<bool>(f.size(), true), ids);
    added.Add(one.Result());
  }
  const DetectionMetrics a = together.Result(), b = added.Result();
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.features, b.features);
  EXPECT_EQ(a.true_positive_features, b.true_positive_features);
  EXPECT_EQ(a.objects_eligible, b.objects_eligible);
  EXPECT_EQ(a.objects_detected, b.objects_detected);
  EXPECT_EQ(a.candidates_kept, b.candidates_kept);
  EXPECT_EQ(a.kept_true_features, b.kept_true_features);
  EXPECT_EQ(a.detection_precision, b.detection_precision);
  EXPECT_EQ(a.detection_recall, b.detection_recall);
  ASSERT_EQ(a.per_object.size(), b.per_object.size());
  EXPECT_EQ(a.per_object.at(0).frames_detected, b.per_object.at(0).frames_detected);
  EXPECT_EQ(a.frames, 3);
}

TEST(DetectionOptions, DefaultsAreValidAndBrokenFieldsAreNamed) {
  EXPECT_FALSE(DetectionOptions{}.Validate());
  const auto err = DetectionOptions{.min_overlap_frac = 0.0}.Validate();
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("min_overlap_frac"), std::string::npos);
}

}  // namespace
}  // namespace salsa::harness
