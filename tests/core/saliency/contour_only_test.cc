// The shape, upright and interior tests of the contour-only candidates
// (DetectorOptions::contour_only_max_vertices, contour_only_upright_tol_deg,
// contour_only_min_interior_std, contour_only_min_interior_chroma_std): an outline that joins no
// keypoint cluster is a candidate of its own only when it looks like a poster's frame on a wall.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "core/saliency/candidates.h"
#include "core/saliency/detection_types.h"

namespace salsa::saliency {
namespace {

// A plain wall with one textureless filled polygon (no SIFT cluster forms on it):
// `shade` fills it; with `gradient` it runs from shade to shade + 90 left to right.
struct Outline {
  cv::Mat grey;
  cv::Mat mask;  // the polygon
};

Outline PlainOutline(const std::vector<cv::Point>& polygon, int shade, bool gradient) {
  Outline out;
  out.grey = cv::Mat(480, 640, CV_8U, cv::Scalar(200));
  out.mask = cv::Mat::zeros(out.grey.size(), CV_8U);
  cv::fillPoly(out.mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255));
  const cv::Rect box = cv::boundingRect(polygon);
  for (int y = box.y; y < box.br().y; ++y) {
    for (int x = box.x; x < box.br().x; ++x) {
      if (out.mask.at<unsigned char>(y, x) == 0) continue;
      const int ramp = gradient ? 90 * (x - box.x) / box.width : 0;
      out.grey.at<unsigned char>(y, x) = static_cast<unsigned char>(shade + ramp);
    }
  }
  return out;
}

// The share of the polygon that the candidate covering most of it covers.
double Cover(const Candidates& c, const cv::Mat& mask) {
  double best = 0.0;
  for (const Candidate& r : c.regions) {
    cv::Mat full = cv::Mat::zeros(mask.size(), CV_8U);
    r.mask.copyTo(full(r.bbox));
    best = std::max(best, cv::countNonZero(full & mask) / double(cv::countNonZero(mask)));
  }
  return best;
}

// Contour-only candidates with every frame rule off.
DetectorOptions ContourOnly() {
  DetectorOptions o;
  o.contour_only_candidates = true;
  o.contour_only_max_vertices = 0;
  o.contour_only_upright_tol_deg = 0.0;
  o.contour_only_min_interior_std = 0.0;
  o.contour_only_max_cluster_frac = 1.0;
  return o;
}

const std::vector<cv::Point> kRectangle = {{220, 140}, {420, 140}, {420, 320}, {220, 320}};

TEST(ContourOnlyCandidates, ARectangularFrameIsACandidateAndAnLShapeOnlyWithoutTheShapeRule) {
  DetectorOptions o = ContourOnly();
  o.contour_only_max_vertices = 4;
  const Outline frame = PlainOutline(kRectangle, 60, true);
  EXPECT_GT(Cover(ComputeCandidates(frame.grey, o), frame.mask), 0.9);
  const Outline ell = PlainOutline(
      {{200, 130}, {420, 130}, {420, 220}, {300, 220}, {300, 310}, {200, 310}}, 60, true);
  EXPECT_LT(Cover(ComputeCandidates(ell.grey, o), ell.mask), 0.1);
  o.contour_only_max_vertices = 0;  // any outline
  EXPECT_GT(Cover(ComputeCandidates(ell.grey, o), ell.mask), 0.9);
  EXPECT_EQ(Cover(ComputeCandidates(ell.grey, DetectorOptions{}), ell.mask), 0.0);  // defaults
}

// A floor tile seen ahead: a trapezoid whose sides lean 30 deg and more from vertical.
TEST(ContourOnlyCandidates, TheUprightRuleDropsAQuadrilateralWithoutVerticalSides) {
  DetectorOptions o = ContourOnly();
  o.contour_only_max_vertices = 4;
  const Outline tile = PlainOutline({{260, 300}, {380, 300}, {480, 420}, {160, 420}}, 60, true);
  EXPECT_GT(Cover(ComputeCandidates(tile.grey, o), tile.mask), 0.9);
  o.contour_only_upright_tol_deg = 10.0;
  EXPECT_LT(Cover(ComputeCandidates(tile.grey, o), tile.mask), 0.1);
  // A poster seen obliquely: its two sides stay vertical, top and bottom lean.
  const Outline oblique = PlainOutline({{220, 150}, {400, 120}, {400, 350}, {220, 320}}, 60, true);
  EXPECT_GT(Cover(ComputeCandidates(oblique.grey, o), oblique.mask), 0.9);
}

TEST(ContourOnlyCandidates, TheInteriorRuleDropsAPlainPanelAndKeepsAGradient) {
  DetectorOptions o = ContourOnly();
  o.contour_only_max_vertices = 4;
  o.contour_only_min_interior_std = 8.0;
  const Outline plain = PlainOutline(kRectangle, 60, false);
  EXPECT_LT(Cover(ComputeCandidates(plain.grey, o), plain.mask), 0.1);
  const Outline gradient = PlainOutline(kRectangle, 60, true);  // std of a 90-level ramp: 26
  EXPECT_GT(Cover(ComputeCandidates(gradient.grey, o), gradient.mask), 0.9);
  o.contour_only_min_interior_std = 0.0;
  EXPECT_GT(Cover(ComputeCandidates(plain.grey, o), plain.mask), 0.9);
}

// A wall with one filled rectangle whose hue runs from magenta to blue, left to right, at nearly
// constant grey (a smooth colour-gradient poster), or of one colour shaded from 60 % to 100 %
// brightness, left to right (a painted panel lit from one side).
struct ColourOutline {
  cv::Mat bgr, grey, mask;
};

ColourOutline ColourRectangle(bool hue_gradient) {
  ColourOutline out;
  out.bgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
  out.mask = cv::Mat::zeros(out.bgr.size(), CV_8U);
  cv::fillPoly(out.mask, std::vector<std::vector<cv::Point>>{kRectangle}, cv::Scalar(255));
  const cv::Rect box = cv::boundingRect(kRectangle);
  for (int y = box.y; y < box.br().y; ++y) {
    for (int x = box.x; x < box.br().x; ++x) {
      const double t = (x - box.x) / static_cast<double>(box.width);  // 0..1
      const cv::Vec3d colour = hue_gradient ? cv::Vec3d(130 + 60 * t, 40 + 20 * t, 170 - 60 * t)
                                            : cv::Vec3d(40, 90, 170) * (0.6 + 0.4 * t);
      out.bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(colour);
    }
  }
  cv::cvtColor(out.bgr, out.grey, cv::COLOR_BGR2GRAY);
  return out;
}

TEST(ContourOnlyCandidates, TheChromaAlternativeKeepsAHueGradientAndDropsAShadedPanel) {
  DetectorOptions o = ContourOnly();
  o.contour_only_max_vertices = 4;
  o.contour_only_min_interior_std = 8.0;
  const ColourOutline gradient = ColourRectangle(true);
  cv::Scalar mean, grey_std;
  cv::meanStdDev(gradient.grey, mean, grey_std, gradient.mask);
  ASSERT_LT(grey_std[0], 8.0);  // the grey test alone drops it
  EXPECT_LT(Cover(ComputeCandidates(gradient.grey, gradient.bgr, o), gradient.mask), 0.1);
  o.contour_only_min_interior_chroma_std = 0.02;  // the ramp's: about 0.058
  EXPECT_GT(Cover(ComputeCandidates(gradient.grey, gradient.bgr, o), gradient.mask), 0.9);
  EXPECT_LT(Cover(ComputeCandidates(gradient.grey, o), gradient.mask), 0.1);  // no colour given
  o.contour_only_min_interior_std = 0.0;  // the chroma test on its own
  EXPECT_GT(Cover(ComputeCandidates(gradient.grey, gradient.bgr, o), gradient.mask), 0.9);
  const ColourOutline panel = ColourRectangle(false);
  cv::meanStdDev(panel.grey, mean, grey_std, panel.mask);
  ASSERT_GT(grey_std[0], 8.0);  // the shading varies its grey; its chromaticity stays
  EXPECT_LT(Cover(ComputeCandidates(panel.grey, panel.bgr, o), panel.mask), 0.1);
  o.contour_only_min_interior_std = 8.0;  // passing either test is enough
  EXPECT_GT(Cover(ComputeCandidates(panel.grey, panel.bgr, o), panel.mask), 0.9);
}

// A frame with a keypoint cluster on one corner of it, too small a share to join: by default
// the frame with the cluster cut out is a candidate, whose centroid lies off the frame's centre;
// with contour_only_max_cluster_frac it is background and the cluster stays its own candidate.
TEST(ContourOnlyCandidates, AFramePartlyCoveredByAClusterIsNotCutAroundIt) {
  Outline frame = PlainOutline(kRectangle, 60, true);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255), corner(0, 50);
  for (int k = 0; k < 80; ++k) {
    cv::circle(frame.grey, {228 + corner(rng), 148 + corner(rng)}, 2 + k % 3, cv::Scalar(byte(rng)),
               cv::FILLED);
  }
  DetectorOptions o = ContourOnly();
  o.contour_only_max_vertices = 4;
  const Candidates cut = ComputeCandidates(frame.grey, o);
  ASSERT_GE(cut.num_clusters, 1);
  EXPECT_GT(Cover(cut, frame.mask), 0.7);  // the frame less the corner
  o.contour_only_max_cluster_frac = 0.1;
  const Candidates kept_whole = ComputeCandidates(frame.grey, o);
  EXPECT_LT(Cover(kept_whole, frame.mask), 0.3);  // the corner's cluster only
  EXPECT_GE(kept_whole.regions.size(), 1u);
}

}  // namespace
}  // namespace salsa::saliency
