#include "core/saliency/feature_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

#include "core/saliency/candidates.h"
#include "core/saliency/saliency_map.h"
#include "core/saliency/selection.h"
#include "tests/core/saliency/synthetic_scene.h"

namespace salsa::saliency {
namespace {

// Fraction of rect covered by the candidate's mask.
double Coverage(const cv::Rect& bbox, const cv::Mat& mask, const cv::Rect& rect, cv::Size image) {
  const cv::Mat full = FullImageMask(mask, bbox, image);
  return cv::countNonZero(full(rect)) / static_cast<double>(rect.area());
}

void ExpectNoNan(const DetectionResult& r) {
  for (const auto& c : r.candidates) {
    EXPECT_TRUE(std::isfinite(c.s_in) && std::isfinite(c.s_out) && std::isfinite(c.ratio));
  }
}

class PostersAndCamouflage : public ::testing::TestWithParam<testing::Camouflage> {};

// The paper's reading (DetectorOptions::Paper): each synthetic poster is one selected
// feature covering it. (The defaults link only dense keypoints, and this poster's
// seven blobs are sparse: see DefaultsSelectOnlyPosterPixels.)
TEST_P(PostersAndCamouflage, SelectsThePostersAndRejectsAPatchInWallColours) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({640, 480}, 7, GetParam());
  const DetectorOptions paper = DetectorOptions::Paper();
  const FeatureDetector detector{paper};
  const DetectionResult r = detector.Detect(scene.bgr);
  ExpectNoNan(r);
  for (const cv::Rect& poster : scene.posters) {
    bool found = false;
    for (const SalientFeature& f : r.features) {
      found = found || Coverage(f.bbox, f.mask, poster, scene.bgr.size()) > 0.8;
    }
    EXPECT_TRUE(found) << "poster " << poster;
  }
  // The camouflage patch must be a candidate (it is textured) yet not selected.
  int patch_candidates = 0;
  for (const ScoredCandidate& c : r.candidates) {
    if (Coverage(c.bbox, c.mask, scene.camouflage, scene.bgr.size()) < 0.3) continue;
    ++patch_candidates;
    EXPECT_FALSE(c.selected) << "s_in " << c.s_in << " s_out " << c.s_out << " ratio " << c.ratio;
  }
  EXPECT_GE(patch_candidates, 1);
  EXPECT_EQ(r.num_selected, static_cast<int>(r.features.size()));
  EXPECT_EQ(r.num_candidates, static_cast<int>(r.candidates.size()));
  for (const SalientFeature& f : r.features) {
    EXPECT_EQ(f.mask.size(), f.bbox.size());
    EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.keypoints.size()));
    EXPECT_GT(f.keypoints.size(), 0u);
    EXPECT_GE(f.ratio, paper.min_contrast_ratio);
  }
}

// With the defaults every selected feature is mostly (>= 50 %, the harness rule) on a
// poster, each poster has one, and nothing selected lies on the camouflage patch.
TEST_P(PostersAndCamouflage, DefaultsSelectOnlyPosterPixels) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({640, 480}, 7, GetParam());
  const DetectionResult r = FeatureDetector(DetectorOptions{}).Detect(scene.bgr);
  ExpectNoNan(r);
  std::vector<int> found(scene.posters.size(), 0);
  for (const SalientFeature& f : r.features) {
    const cv::Mat full = FullImageMask(f.mask, f.bbox, scene.bgr.size());
    const double area = cv::countNonZero(full);
    bool on_poster = false;
    for (size_t p = 0; p < scene.posters.size(); ++p) {
      if (cv::countNonZero(full(scene.posters[p])) >= 0.5 * area) {
        on_poster = true;
        ++found[p];
      }
    }
    EXPECT_TRUE(on_poster) << "feature " << f.bbox;
    EXPECT_EQ(cv::countNonZero(full(scene.camouflage)), 0) << "feature " << f.bbox;
  }
  for (size_t p = 0; p < scene.posters.size(); ++p) EXPECT_GE(found[p], 1) << scene.posters[p];
}

INSTANTIATE_TEST_SUITE_P(FeatureDetector, PostersAndCamouflage,
                         ::testing::Values(testing::Camouflage::kWallShades,
                                           testing::Camouflage::kDarkerWall));

TEST(FeatureDetector, ShannonEntropyModeAlsoSelectsThePosters) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom();
  DetectorOptions o;
  o.entropy_mode = EntropyMode::kNormalisedShannon;
  const DetectionResult r = FeatureDetector(o).Detect(scene.bgr);
  EXPECT_EQ(r.num_selected, static_cast<int>(scene.posters.size()));
}

TEST(FeatureDetector, DebugMapsAreFilledOnlyWhenAsked) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({320, 240});
  const FeatureDetector detector{DetectorOptions{}};
  DetectionDebug debug;
  const DetectionResult with = detector.Detect(scene.bgr, &debug);
  const cv::Size size = scene.bgr.size();
  for (const cv::Mat* m : {&debug.hue_deg, &debug.sat, &debug.val, &debug.uniformity_combined,
                           &debug.entropy_combined, &debug.saliency, &debug.candidates.feature_mask,
                           &debug.candidates.cluster_mask, &debug.candidates.contour_mask}) {
    EXPECT_EQ(m->size(), size);
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(debug.uniformity_feature[c].size(), size);
    EXPECT_EQ(debug.uniformity_background[c].size(), size);
    EXPECT_EQ(debug.entropy[c].size(), size);
  }
  EXPECT_EQ(debug.candidates.keypoints.size(), static_cast<size_t>(with.num_keypoints));
  double lo, hi;
  cv::minMaxLoc(debug.saliency, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  // Same answer without debug.
  const DetectionResult without = detector.Detect(scene.bgr);
  EXPECT_EQ(without.num_selected, with.num_selected);
  EXPECT_EQ(without.num_candidates, with.num_candidates);
}

TEST(FeatureDetector, TimingsAreFilled) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({320, 240});
  const DetectionResult r = FeatureDetector(DetectorOptions{}).Detect(scene.bgr);
  EXPECT_GT(r.timings.sift_ms, 0.0);
  EXPECT_GT(r.timings.total_ms, r.timings.sift_ms);
  const StageTimings& t = r.timings;
  const double stages = t.sift_ms + t.clusters_ms + t.contours_ms + t.components_ms + t.hsv_ms +
                        t.uniformity_ms + t.entropy_ms + t.saliency_ms + t.selection_ms;
  EXPECT_GT(t.selection_ms, 0.0);
  EXPECT_GT(t.saliency_ms, 0.0);
  EXPECT_LE(stages, t.total_ms);
}

TEST(FeatureDetector, EachStageFillsOnlyTheTimingsItIsGiven) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({320, 240});
  cv::Mat grey;
  cv::cvtColor(scene.bgr, grey, cv::COLOR_BGR2GRAY);
  const DetectorOptions o;
  StageTimings t;
  const Candidates c = ComputeCandidates(grey, o, &t);
  EXPECT_GT(t.sift_ms, 0.0);
  EXPECT_EQ(t.hsv_ms, 0.0);
  const cv::Mat map = ComputeSaliencyMap(scene.bgr, c.feature_mask, o, &t);
  EXPECT_GT(t.hsv_ms, 0.0);
  EXPECT_EQ(t.selection_ms, 0.0);
  const DetectionResult r = SelectCandidates(c, map, o, &t);
  EXPECT_GT(t.selection_ms, 0.0);
  EXPECT_EQ(t.total_ms, 0.0);
  EXPECT_EQ(r.timings.selection_ms, 0.0);  // only Detect fills the result's timings
}

TEST(FeatureDetector, SerialAndParallelGiveTheSameResult) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({320, 240});
  DetectorOptions serial;
  serial.parallel = false;
  const DetectionResult a = FeatureDetector(serial).Detect(scene.bgr);
  const DetectionResult b = FeatureDetector(DetectorOptions{}).Detect(scene.bgr);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (size_t k = 0; k < a.candidates.size(); ++k) {
    EXPECT_EQ(a.candidates[k].s_in, b.candidates[k].s_in);
    EXPECT_EQ(a.candidates[k].selected, b.candidates[k].selected);
  }
}

TEST(FeatureDetector, InvalidOptionsThrowNamingTheField) {
  DetectorOptions o;
  o.ring_px = -3;
  try {
    FeatureDetector d(o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ring_px"), std::string::npos);
  }
}

TEST(FeatureDetector, DegenerateImagesGiveNoFeaturesAndNoNan) {
  const FeatureDetector detector{DetectorOptions{}};
  const std::vector<cv::Mat> images = {
      cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 150, 180)),  // uniform colour
      cv::Mat::zeros(480, 640, CV_8UC3),                      // all black
      cv::Mat(480, 640, CV_8UC3, cv::Scalar(255, 255, 255)),  // all white
      cv::Mat(1, 1, CV_8UC3, cv::Scalar(10, 20, 30)),         // 1×1
      cv::Mat(8, 8, CV_8UC3, cv::Scalar(10, 20, 30)),         // 8×8
      cv::Mat(2, 300, CV_8UC3, cv::Scalar(0, 0, 255)),        // a thin strip
  };
  for (const cv::Mat& img : images) {
    DetectionDebug debug;
    const DetectionResult r = detector.Detect(img, &debug);
    EXPECT_EQ(r.num_selected, 0) << img.size();
    EXPECT_EQ(cv::countNonZero(debug.saliency != debug.saliency), 0) << "NaN in saliency";
    ExpectNoNan(r);
  }
}

TEST(FeatureDetector, RandomTinyImagesNeverCrashOrGiveNan) {
  const FeatureDetector detector{DetectorOptions{}};
  for (cv::Size s :
       {cv::Size(1, 1), cv::Size(3, 2), cv::Size(8, 8), cv::Size(17, 15), cv::Size(40, 30)}) {
    cv::Mat img(s, CV_8UC3);
    cv::randu(img, 0, 256);
    DetectionDebug debug;
    const DetectionResult r = detector.Detect(img, &debug);
    ExpectNoNan(r);
    EXPECT_EQ(cv::countNonZero(debug.saliency != debug.saliency), 0);
  }
}

TEST(FeatureDetector, NoKeypointsAndNoContoursGiveNoCandidates) {
  // A smooth gradient: no SIFT keypoint, no closed contour.
  cv::Mat img(240, 320, CV_8UC3);
  for (int c = 0; c < img.cols; ++c) img.col(c).setTo(cv::Scalar(100, 120, 60 + c / 4));
  const DetectionResult r = FeatureDetector(DetectorOptions{}).Detect(img);
  EXPECT_EQ(r.num_candidates, 0);
  EXPECT_EQ(r.num_selected, 0);
}

TEST(FeatureDetector, GreyInputIsTakenAsColourlessBgr) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({320, 240});
  cv::Mat grey;
  cv::cvtColor(scene.bgr, grey, cv::COLOR_BGR2GRAY);
  DetectionDebug debug;
  const DetectionResult r = FeatureDetector(DetectorOptions{}).Detect(grey, &debug);
  EXPECT_EQ(cv::countNonZero(debug.hue_defined), 0);
  EXPECT_EQ(cv::countNonZero(debug.sat), 0);
  EXPECT_GT(r.num_keypoints, 0);
  ExpectNoNan(r);
}

TEST(FeatureDetector, BgraInputGivesTheSameAsBgr) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom({320, 240});
  cv::Mat bgra;
  cv::cvtColor(scene.bgr, bgra, cv::COLOR_BGR2BGRA);
  const FeatureDetector detector{DetectorOptions{}};
  EXPECT_EQ(detector.Detect(bgra).num_selected, detector.Detect(scene.bgr).num_selected);
}

TEST(FeatureDetector, EmptyOrWrongDepthOrChannelsThrow) {
  const FeatureDetector detector{DetectorOptions{}};
  EXPECT_THROW(detector.Detect(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(detector.Detect(cv::Mat::zeros(20, 20, CV_32FC3)), std::invalid_argument);
  EXPECT_THROW(detector.Detect(cv::Mat::zeros(20, 20, CV_16UC1)), std::invalid_argument);
  EXPECT_THROW(detector.Detect(cv::Mat::zeros(20, 20, CV_8UC2)), std::invalid_argument);
}

class CandidateForms : public ::testing::TestWithParam<int> {};

// 0: the paper's union; 1: split with the contour-only pieces kept (labelled after the
// cluster regions); 2: the defaults.
DetectorOptions CandidateFormOptions(int k) {
  if (k == 0) return DetectorOptions::Paper();
  DetectorOptions o = DetectorOptions::Paper();
  o.candidate_form = CandidateForm::kSplit;
  o.contour_levels = ContourLevels::kAll;
  o.contour_only_candidates = true;
  return k == 1 ? o : DetectorOptions{};
}

TEST_P(CandidateForms, MasksAreBboxLocalAndLabelsMatch) {
  const testing::SyntheticScene scene = testing::MakeSyntheticRoom();
  cv::Mat grey;
  cv::cvtColor(scene.bgr, grey, cv::COLOR_BGR2GRAY);
  const Candidates c = ComputeCandidates(grey, CandidateFormOptions(GetParam()));
  ASSERT_GE(c.regions.size(), GetParam() == 2 ? 2u : 3u);
  EXPECT_EQ(c.descriptors.rows, static_cast<int>(c.keypoints.size()));
  int covered = 0;
  for (size_t k = 0; k < c.regions.size(); ++k) {
    const Candidate& r = c.regions[k];
    EXPECT_EQ(r.mask.size(), r.bbox.size());
    EXPECT_EQ(cv::countNonZero(r.mask), r.area_px);
    EXPECT_EQ(cv::countNonZero(c.labels(r.bbox) == static_cast<int>(k + 1)), r.area_px);
    covered += r.area_px;
    for (int i : r.keypoint_indices) {
      const cv::Point p(cvRound(c.keypoints[i].pt.x), cvRound(c.keypoints[i].pt.y));
      EXPECT_EQ(c.labels.at<int>(p), static_cast<int>(k + 1));
    }
  }
  EXPECT_EQ(covered, cv::countNonZero(c.feature_mask));
  EXPECT_EQ(covered, cv::countNonZero(c.labels > 0));
}

INSTANTIATE_TEST_SUITE_P(ComputeCandidates, CandidateForms, ::testing::Values(0, 1, 2));

// A closed wall outline around a textured poster: the paper's union makes one
// candidate of wall and poster; kSplit keeps the poster's cluster apart (the outline
// is far bigger than the cluster inside it) and, by default, leaves the wall out.
TEST(ComputeCandidates, SplitKeepsAPosterApartFromTheWallOutlineAroundIt) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
  const cv::Rect wall(140, 90, 360, 300), poster(260, 180, 120, 120);  // wall < half the image
  img(wall).setTo(cv::Scalar(150, 170, 190));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255), u(0, 110);
  img(poster).setTo(cv::Scalar(240, 240, 240));
  for (int k = 0; k < 120; ++k) {
    // One draw per statement: argument order is unspecified (this is gcc's,
    // right to left: the scene the test was written on, on every compiler).
    const int dy = u(rng), dx = u(rng);
    const cv::Point p(poster.x + dx, poster.y + dy);
    const int red = byte(rng), green = byte(rng), blue = byte(rng);
    cv::circle(img, p, 3 + k % 5, cv::Scalar(blue, green, red), cv::FILLED);
  }
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  auto largest_on_poster = [&](const Candidates& c) {
    double best = 0.0;  // share of the candidate's pixels on the poster
    for (const Candidate& r : c.regions) {
      const cv::Mat full = FullImageMask(r.mask, r.bbox, img.size());
      if (cv::countNonZero(full(poster)) > 0)
        best = std::max(best, cv::countNonZero(full(poster)) / double(r.area_px));
    }
    return best;
  };
  const Candidates paper = ComputeCandidates(grey, DetectorOptions::Paper());
  const Candidates split = ComputeCandidates(grey, DetectorOptions{});
  EXPECT_LT(largest_on_poster(paper), 0.2);
  EXPECT_GT(largest_on_poster(split), 0.8);
  for (const Candidate& r : split.regions) EXPECT_LT(r.area_px, wall.area() / 4) << r.bbox;
}

// A poster with a clean frame (the polygon `outline`, inside the box 200..420 x
// 130..310 on a wall) whose texture is sparse except in its top-left corner:
// only that corner clusters (core points). Grey image; `poster` is its mask.
struct SparsePoster {
  cv::Mat grey, poster;
};
SparsePoster SparselyTexturedPoster(const std::vector<cv::Point>& outline) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
  const cv::Rect wall(100, 60, 440, 330);
  img(wall).setTo(cv::Scalar(150, 170, 190));
  SparsePoster out;
  out.poster = cv::Mat::zeros(img.size(), CV_8U);
  cv::fillPoly(out.poster, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255));
  img.setTo(cv::Scalar(235, 235, 235), out.poster);
  cv::polylines(img, std::vector<std::vector<cv::Point>>{outline}, true, cv::Scalar(40, 40, 40), 3);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(40, 200), corner(0, 44);
  for (int k = 0; k < 60; ++k) {  // the dense corner
    const int dy = corner(rng);
    const int dx = corner(rng);
    const int grey_level = byte(rng);
    cv::circle(img, {212 + dx, 142 + dy}, 2 + k % 3, cv::Scalar::all(grey_level), cv::FILLED);
  }
  for (int y = 150; y < 298; y += 34) {  // sparse dots elsewhere, inside the frame
    for (int x = 220; x < 408; x += 34) {
      if ((x < 270 && y < 200) || out.poster.at<unsigned char>(y, x) == 0) continue;
      const int grey_level = byte(rng);
      cv::circle(img, {x, y}, 4, cv::Scalar::all(grey_level), cv::FILLED);
    }
  }
  cv::cvtColor(img, out.grey, cv::COLOR_BGR2GRAY);
  return out;
}

// The share of the poster that the candidate covering most of it covers.
double PosterCover(const Candidates& c, const cv::Mat& poster) {
  double best = 0.0;
  for (const Candidate& r : c.regions) {
    const cv::Mat full = FullImageMask(r.mask, r.bbox, poster.size());
    best = std::max(best, cv::countNonZero(full & poster) / double(cv::countNonZero(poster)));
  }
  return best;
}

// By default the candidate is the corner's patch and its centroid is far from
// the poster's centre. With contour_texture_frac the textured outline joins:
// the candidate is the whole poster. The wall's outline around it is textured
// only where the poster is, and stays out.
TEST(ComputeCandidates, ATexturedOutlineJoinsAsTheWholePoster) {
  const cv::Rect box(200, 130, 220, 180);
  const SparsePoster p =
      SparselyTexturedPoster({box.tl(), {box.br().x, box.y}, box.br(), {box.x, box.br().y}});
  DetectorOptions o;
  o.contour_only_candidates = false;  // the frame on its own would cover the poster
  o.contour_texture_frac = 0.0;
  const Candidates plain = ComputeCandidates(p.grey, o);
  EXPECT_GE(plain.num_clusters, 1);
  EXPECT_LT(PosterCover(plain, p.poster), 0.3)
      << plain.num_clusters << " clusters, " << plain.keypoints.size() << " keypoints";
  o.contour_texture_frac = 0.6;
  o.contour_texture_max_vertices = 0;
  const Candidates textured = ComputeCandidates(p.grey, o);
  EXPECT_GT(PosterCover(textured, p.poster), 0.9);
  for (const Candidate& r : textured.regions) EXPECT_LT(r.area_px, 1.2 * box.area()) << r.bbox;
  o.contour_texture_max_vertices = 4;  // a rectangle's frame is a convex quadrilateral
  EXPECT_GT(PosterCover(ComputeCandidates(p.grey, o), p.poster), 0.9);
}

// contour_texture_max_vertices: a textured outline that is not a simple convex
// polygon (here an L, six corners, one of them reflex) joins only without it.
TEST(ComputeCandidates, OnlyASimpleConvexTexturedOutlineJoinsWithMaxVertices) {
  const SparsePoster p = SparselyTexturedPoster(
      {{200, 130}, {420, 130}, {420, 220}, {300, 220}, {300, 310}, {200, 310}});
  DetectorOptions o;
  o.contour_only_candidates = false;  // the frame on its own would cover the poster
  o.contour_texture_frac = 0.6;
  o.contour_texture_max_vertices = 0;
  EXPECT_GT(PosterCover(ComputeCandidates(p.grey, o), p.poster), 0.9);
  o.contour_texture_max_vertices = 6;  // six corners, but not convex
  EXPECT_LT(PosterCover(ComputeCandidates(p.grey, o), p.poster), 0.5);
  o.contour_texture_max_vertices = 4;
  EXPECT_LT(PosterCover(ComputeCandidates(p.grey, o), p.poster), 0.5);
}

// The texture test needs texture inside the outline: an outline thinner than a
// keypoint disk's diameter (a strip of wall between a table leg and the wall's
// edge, say), which a few keypoints on its edges cover whole, does not join the
// textured cluster it touches.
TEST(ComputeCandidates, AThinOutlineBesideAClusterDoesNotJoinForTexture) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(190, 200, 210));
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> byte(20, 230), dx(0, 110), dy(0, 70);
  for (int k = 0; k < 220; ++k) {  // a densely textured block: one cluster
    const int grey_level = byte(rng);
    cv::circle(img, {150 + dx(rng), 60 + dy(rng)}, 2 + k % 3, cv::Scalar::all(grey_level),
               cv::FILLED);
  }
  // A plain 30 px outline from under the block, with a column of dots down one side.
  const cv::Rect strip(180, 139, 30, 300);
  cv::rectangle(img, strip, cv::Scalar(40, 40, 40), 3);
  for (int y = strip.y + 14; y < strip.br().y - 40; y += 26)
    cv::circle(img, {strip.x + 9, y}, 3, cv::Scalar::all(byte(rng)), cv::FILLED);
  cv::Mat grey, mask = cv::Mat::zeros(img.size(), CV_8U);
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  mask(strip).setTo(255);
  DetectorOptions o;
  o.contour_only_candidates = false;  // the frame on its own would cover the poster
  o.contour_texture_frac = 0.0;
  ASSERT_LT(PosterCover(ComputeCandidates(grey, o), mask), 0.5);  // the clusters do not take it
  o.contour_texture_frac = 0.6;                  // its keypoints' 38 px disks would cover all of it
  ASSERT_EQ(o.contour_texture_max_vertices, 4);  // the strip's outline is a rectangle
  EXPECT_LT(PosterCover(ComputeCandidates(grey, o), mask), 0.5);
}

}  // namespace
}  // namespace salsa::saliency
