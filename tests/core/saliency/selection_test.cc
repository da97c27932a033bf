#include "core/saliency/selection.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace salsa::saliency {
namespace {

// Two square candidates with hand-made keypoints, no SIFT involved.
Candidates TwoSquares() {
  Candidates c;
  c.labels = cv::Mat::zeros(100, 200, CV_32S);
  c.labels(cv::Rect(20, 20, 30, 30)).setTo(1);
  c.labels(cv::Rect(120, 20, 30, 30)).setTo(2);
  for (int k = 1; k <= 2; ++k) {
    Candidate r;
    r.bbox = k == 1 ? cv::Rect(20, 20, 30, 30) : cv::Rect(120, 20, 30, 30);
    r.mask = cv::Mat(30, 30, CV_8U, cv::Scalar(255));
    r.area_px = 900;
    c.regions.push_back(r);
  }
  c.keypoints = {cv::KeyPoint(30, 30, 4), cv::KeyPoint(130, 30, 4), cv::KeyPoint(35, 40, 4)};
  c.descriptors = cv::Mat(3, 128, CV_32F);
  for (int i = 0; i < 3; ++i) c.descriptors.row(i).setTo(float(i));
  c.regions[0].keypoint_indices = {0, 2};
  c.regions[1].keypoint_indices = {1};
  return c;
}

TEST(SelectCandidates, KeepsARegionMuchMoreSalientThanItsRingAndDropsAFlatOne) {
  const Candidates c = TwoSquares();
  cv::Mat s(100, 200, CV_32F, cv::Scalar(0.1));
  s(cv::Rect(20, 20, 30, 30)).setTo(0.8);  // candidate 0 stands out; candidate 1 is like its ring
  const DetectionResult r = SelectCandidates(c, s, DetectorOptions{});
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_TRUE(r.candidates[0].selected);
  EXPECT_FALSE(r.candidates[1].selected);
  EXPECT_NEAR(r.candidates[0].s_in, 0.8, 1e-6);
  EXPECT_NEAR(r.candidates[0].s_out, 0.1, 1e-6);
  EXPECT_NEAR(r.candidates[0].ratio, 8.0, 1e-5);
  EXPECT_NEAR(r.candidates[1].ratio, 1.0, 1e-5);
  ASSERT_EQ(r.features.size(), 1u);
  const SalientFeature& f = r.features[0];
  EXPECT_EQ(f.candidate_index, 0);
  EXPECT_EQ(f.bbox, cv::Rect(20, 20, 30, 30));
  ASSERT_EQ(f.keypoints.size(), 2u);
  ASSERT_EQ(f.descriptors.rows, 2);
  EXPECT_EQ(f.descriptors.type(), CV_32F);
  EXPECT_EQ(f.descriptors.at<float>(1, 0), 2.0f);  // rows follow keypoints: index 2
  EXPECT_FALSE(f.contour.empty());
  const cv::Rect box = cv::boundingRect(f.contour);
  EXPECT_EQ(box, f.bbox);  // the contour is in image coordinates
  EXPECT_EQ(r.num_candidates, 2);
  EXPECT_EQ(r.num_selected, 1);
  EXPECT_EQ(r.num_keypoints, 3);
}

TEST(SelectCandidates, TheRingIsOnlyRingPxWide) {
  const Candidates c = TwoSquares();
  cv::Mat s(100, 200, CV_32F, cv::Scalar(0.9));
  s(cv::Rect(10, 10, 50, 50)).setTo(0.1);  // 10 px of low saliency around candidate 0 …
  s(cv::Rect(20, 20, 30, 30)).setTo(0.8);  // … and high saliency beyond that
  DetectorOptions o;
  o.ring_px = 8;
  EXPECT_TRUE(SelectCandidates(c, s, o).candidates[0].selected);
  o.ring_px = 20;
  EXPECT_FALSE(SelectCandidates(c, s, o).candidates[0].selected);
}

TEST(SelectCandidates, AppliesMinSaliencyAndGivesAFiniteRatioOnAZeroRing) {
  const Candidates c = TwoSquares();
  cv::Mat s = cv::Mat::zeros(100, 200, CV_32F);
  s(cv::Rect(20, 20, 30, 30)).setTo(0.03);
  DetectorOptions o;
  o.min_saliency = 0.05;
  const DetectionResult r = SelectCandidates(c, s, o);
  EXPECT_FALSE(r.candidates[0].selected);  // contrast is infinite but s_in is too low
  EXPECT_TRUE(std::isfinite(r.candidates[0].ratio));
  EXPECT_EQ(r.candidates[1].ratio, 0.0);  // 0 / 0 is 0, not NaN
  o.min_saliency = 0.02;
  EXPECT_TRUE(SelectCandidates(c, s, o).candidates[0].selected);
}

// One candidate at `box` in a 200 x 100 map that is 0.8 inside it and 0.05 around.
DetectionResult SelectOne(const cv::Rect& box, const DetectorOptions& o) {
  Candidates c;
  c.labels = cv::Mat::zeros(100, 200, CV_32S);
  c.labels(box).setTo(1);
  Candidate r;
  r.bbox = box;
  r.mask = cv::Mat(box.height, box.width, CV_8U, cv::Scalar(255));
  r.area_px = box.area();
  c.regions.push_back(r);
  c.descriptors = cv::Mat(0, 128, CV_32F);
  cv::Mat s(100, 200, CV_32F, cv::Scalar(0.05));
  s(box).setTo(0.8);
  return SelectCandidates(c, s, o);
}

TEST(SelectCandidates, ACandidateThatFillsTheFrameHasNoSurroundToStandOutFrom) {
  // The ring of a region 1 px from every edge is almost all outside the image.
  const cv::Rect frame(1, 1, 198, 98);
  const DetectionResult r = SelectOne(frame, DetectorOptions{});
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_GT(r.candidates[0].ratio, 10.0);  // it stands out from the 1 px left of its ring …
  EXPECT_LT(r.candidates[0].surround_frac, 0.15);
  EXPECT_FALSE(r.candidates[0].selected);  // … but that is no surround
  DetectorOptions off;
  off.min_surround_frac = 0.0;
  EXPECT_TRUE(SelectOne(frame, off).candidates[0].selected);
  EXPECT_EQ(DetectorOptions::Paper().min_surround_frac, 0.0);
}

TEST(SelectCandidates, ARegionCutByOneEdgeKeepsMostOfItsRing) {
  const DetectionResult edge = SelectOne(cv::Rect(0, 20, 30, 30), DetectorOptions{});
  EXPECT_GT(edge.candidates[0].surround_frac, 0.6);  // a 30 px square loses its left side
  EXPECT_LT(edge.candidates[0].surround_frac, 0.8);
  EXPECT_TRUE(edge.candidates[0].selected);
  const DetectionResult inside = SelectOne(cv::Rect(50, 20, 30, 30), DetectorOptions{});
  EXPECT_EQ(inside.candidates[0].surround_frac, 1.0);
  DetectorOptions strict;
  strict.min_surround_frac = 0.9;
  EXPECT_FALSE(SelectOne(cv::Rect(0, 20, 30, 30), strict).candidates[0].selected);
  EXPECT_TRUE(SelectOne(cv::Rect(50, 20, 30, 30), strict).candidates[0].selected);
}

TEST(SelectCandidates, AcceptsAnEightBitMapAsValueOver255) {
  const Candidates c = TwoSquares();
  cv::Mat s(100, 200, CV_8U, cv::Scalar(51));
  s(cv::Rect(20, 20, 30, 30)).setTo(204);
  const DetectionResult r = SelectCandidates(c, s, DetectorOptions{});
  EXPECT_NEAR(r.candidates[0].s_in, 0.8, 1e-6);
  EXPECT_TRUE(r.candidates[0].selected);
}

TEST(SelectCandidates, ZeroThresholdsKeepEveryCandidate) {
  DetectorOptions o;
  o.min_contrast_ratio = 0.0;
  o.min_saliency = 0.0;
  const DetectionResult r = SelectCandidates(TwoSquares(), cv::Mat::zeros(100, 200, CV_32F), o);
  EXPECT_EQ(r.num_selected, 2);
}

TEST(SelectCandidates, RejectsAMapOfTheWrongSizeOrType) {
  const Candidates c = TwoSquares();
  EXPECT_THROW(SelectCandidates(c, cv::Mat::zeros(50, 200, CV_32F), DetectorOptions{}),
               std::invalid_argument);
  EXPECT_THROW(SelectCandidates(c, cv::Mat::zeros(100, 200, CV_64F), DetectorOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace salsa::saliency
