// The frame step on a synthetic rectified pair: the right image is the left
// shifted by a constant disparity, so every feature lies on one plane at
// range fx * baseline / d straight ahead.
#include "core/pipeline/frame_step.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <thread>

#include "tests/core/saliency/synthetic_scene.h"

namespace salsa::pipeline {
namespace {

constexpr int kDisparityPx = 20;

struct Pair {
  cv::Mat left, right;
};

Pair SyntheticPair() {
  Pair p;
  p.left = saliency::testing::MakeSyntheticRoom().bgr;
  // x_right = x_left - d: the right camera sits to the left camera's right.
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -kDisparityPx, 0, 1, 0);
  cv::warpAffine(p.left, p.right, shift, p.left.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  return p;
}

stereo::StereoRig Rig() {
  stereo::StereoRig rig;  // fx 500, cx 320, baseline 0.12 m, at the robot origin
  return rig;
}

TEST(FrameStep, MeasuresTheFeaturesOfAPairAtTheirRange) {
  FrameStep step(saliency::DetectorOptions{}, Rig(), stereo::StereoOptions{});
  const Pair p = SyntheticPair();
  const FrameMeasurement m = step.Measure(p.left, p.right);
  EXPECT_FALSE(m.repeated);
  ASSERT_FALSE(m.detection.features.empty());
  EXPECT_EQ(m.stereo.features.size(), m.detection.features.size());
  ASSERT_FALSE(m.observations.empty());
  const double range_m = 500.0 * 0.12 / kDisparityPx;  // 3 m to the plane
  for (const auto& o : m.observations) {
    // The plane is at depth 3 m: a feature off the axis is a little further.
    EXPECT_GE(o.range_m, range_m * 0.97) << o.feature_index;
    EXPECT_LE(o.range_m, range_m * 1.25) << o.feature_index;
  }
  // Detect alone gives the same features as the step's detection.
  EXPECT_EQ(step.Detect(p.left).features.size(), m.detection.features.size());
}

TEST(FrameStep, UpdatesTheFilterAndSkipsARepeatedPair) {
  FrameStep step(saliency::DetectorOptions{}, Rig(), stereo::StereoOptions{});
  slam::EkfSlam ekf(slam::SlamOptions{}, geometry::Pose2{0, 0, 0});
  const Pair p = SyntheticPair();
  const FrameMeasurement first = step.Measure(p.left, p.right);
  const slam::UpdateSummary s = FrameStep::Update(ekf, first);
  EXPECT_EQ(s.outcomes.size(), first.observations.size());
  const int landmarks = ekf.landmark_count();
  EXPECT_GT(landmarks, 0);

  const FrameMeasurement again = step.Measure(p.left.clone(), p.right.clone());
  EXPECT_TRUE(again.repeated);
  EXPECT_TRUE(again.detection.features.empty());
  EXPECT_TRUE(FrameStep::Update(ekf, again).outcomes.empty());
  EXPECT_EQ(ekf.landmark_count(), landmarks);

  // A different pair is measured again.
  cv::Mat brighter = p.left + cv::Scalar::all(1);
  EXPECT_FALSE(step.Measure(brighter, p.right).repeated);
}

// What `run` does on two cores: frames k and k+1 measured at once on two
// threads give, each, what the pair gives measured alone.
TEST(FrameStep, TwoPairsMeasuredAtOnceGiveWhatEachGivesAlone) {
  FrameStep step(saliency::DetectorOptions{}, Rig(), stereo::StereoOptions{});
  const Pair p = SyntheticPair();
  Pair q;
  cv::flip(p.left, q.left, 1);  // another pair: the room mirrored, the same disparity
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -kDisparityPx, 0, 1, 0);
  cv::warpAffine(q.left, q.right, shift, q.left.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  const FrameMeasurement p_alone = step.MeasureNew(p.left, p.right);
  const FrameMeasurement q_alone = step.MeasureNew(q.left, q.right);
  for (int round = 0; round < 3; ++round) {
    FrameMeasurement p_at_once, q_at_once;
    std::thread other([&] { q_at_once = step.MeasureNew(q.left, q.right); });
    p_at_once = step.MeasureNew(p.left, p.right);
    other.join();
    for (const auto* pair : {&p_alone, &q_alone}) {
      const FrameMeasurement& at_once = pair == &p_alone ? p_at_once : q_at_once;
      ASSERT_EQ(at_once.observations.size(), pair->observations.size());
      ASSERT_FALSE(pair->observations.empty());
      for (std::size_t i = 0; i < pair->observations.size(); ++i) {
        EXPECT_EQ(at_once.observations[i].feature_index, pair->observations[i].feature_index);
        EXPECT_EQ(at_once.observations[i].range_m, pair->observations[i].range_m);
        EXPECT_EQ(at_once.observations[i].bearing_rad, pair->observations[i].bearing_rad);
      }
    }
  }
  // MeasureNew keeps nothing: the repeat check still sees p for the first time.
  EXPECT_FALSE(step.IsRepeat(p.left, p.right));
  EXPECT_TRUE(step.IsRepeat(p.left.clone(), p.right.clone()));
  EXPECT_FALSE(step.IsRepeat(q.left, q.right));
}

TEST(FrameStep, KnownKeysUpdateWithoutDataAssociation) {
  FrameStep step(saliency::DetectorOptions{}, Rig(), stereo::StereoOptions{});
  slam::EkfSlam ekf(slam::SlamOptions{}, geometry::Pose2{0, 0, 0});
  const Pair p = SyntheticPair();
  const FrameMeasurement m = step.Measure(p.left, p.right);
  ASSERT_FALSE(m.observations.empty());
  const std::vector<std::string> keys(m.observations.size(), "");  // no object for any
  const slam::UpdateSummary s = FrameStep::Update(ekf, m, &keys);
  ASSERT_EQ(s.outcomes.size(), m.observations.size());
  for (const auto& o : s.outcomes) EXPECT_EQ(o.decision, slam::AssociationDecision::kNoOracleKey);
  EXPECT_EQ(ekf.landmark_count(), 0);
}

}  // namespace
}  // namespace salsa::pipeline
