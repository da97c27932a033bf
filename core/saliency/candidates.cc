#include "core/saliency/candidates.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <climits>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/features/sift.h"
#include "core/saliency/contour_regions.h"
#include "core/saliency/keypoint_clusters.h"

namespace salsa::saliency {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The 8-connected components of mask with at least min_area_px pixels as
// candidates, labelled 1..n in `labels` (0 elsewhere, smaller components too).
void LabelComponents(const cv::Mat& mask, double min_area_px, cv::Mat& labels,
                     std::vector<Candidate>& regions) {
  cv::Mat raw, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, raw, stats, centroids, 8, CV_32S);
  std::vector<int> relabel(static_cast<size_t>(std::max(n, 1)), 0);
  for (int k = 1; k < n; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < min_area_px) continue;
    Candidate c;
    c.bbox = cv::Rect(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                      stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    c.area_px = stats.at<int>(k, cv::CC_STAT_AREA);
    c.mask = raw(c.bbox) == k;
    regions.push_back(std::move(c));
    relabel[k] = static_cast<int>(regions.size());
  }
  if (n <= 1 || static_cast<int>(regions.size()) == n - 1) {
    labels = raw;
    return;
  }
  labels.create(raw.size(), CV_32S);
  for (int r = 0; r < raw.rows; ++r) {
    const int* in = raw.ptr<int>(r);
    int* o = labels.ptr<int>(r);
    for (int x = 0; x < raw.cols; ++x) o[x] = relabel[in[x]];
  }
}

// CandidateForm::kSplit: each filled contour goes to `joined` (with the cluster
// regions) when the cluster regions cover at least attach_frac of it, or when it
// overlaps a cluster region and is textured (texture_frac > 0: it holds at least
// min_keypoints keypoints and the disks of radius_px around those keypoints cover
// at least texture_frac of it; a keypoint outside it, say on the books beside a
// table top, does not texture it, and an outline thinner than a disk's diameter,
// which a few keypoints on its edges cover, cannot show texture this way), else
// to `apart`; apart ends without the joined pixels.
struct SplitRule {
  double attach_frac = 0.5;
  double texture_frac = 0.0;  // 0: no contour joins for its texture
  int min_keypoints = 1;
  double radius_px = 1.0;  // of the disk a keypoint textures
  // > 0: only a convex outline of at most this many corners joins for its texture
  int max_vertices = 0;
  // false: a contour that does not join is background (`apart` stays empty, nothing is tested)
  bool keep_apart = false;
  // a contour that does not join goes to `apart` only when it passes each test that is on: a
  // convex polygon of at most apart_max_vertices corners (> 0), two sides within
  // apart_upright_tol_deg of the image's vertical (> 0), a grey-level standard deviation of at
  // least apart_min_interior_std inside it, its edge left out (> 0), or a chroma standard
  // deviation there of at least apart_min_interior_chroma_std (> 0, with a colour image) (the
  // interior passes either test that is on; both off: no interior test),
  // and cluster regions on at most apart_max_cluster_frac of it (< 1); the others are background
  int apart_max_vertices = 0;
  double apart_upright_tol_deg = 0.0;
  double apart_min_interior_std = 0.0;
  double apart_min_interior_chroma_std = 0.0;
  double apart_max_cluster_frac = 1.0;
};

// The short side of the contour's minimum-area rectangle, px.
double ShortSide(const std::vector<cv::Point>& contour) {
  const cv::Size2f size = cv::minAreaRect(contour).size;
  return std::min(size.width, size.height);
}

// The contour simplified by Douglas-Peucker at 2 % of its perimeter.
std::vector<cv::Point> Simplified(const std::vector<cv::Point>& contour) {
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(contour, polygon, 0.02 * cv::arcLength(contour, true), true);
  return polygon;
}

// How many sides of the closed polygon lie within tol_deg of the image's vertical.
int UprightSides(const std::vector<cv::Point>& polygon, double tol_deg) {
  const double tan_tol = std::tan(tol_deg * CV_PI / 180.0);
  int n = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const cv::Point d = polygon[(i + 1) % polygon.size()] - polygon[i];
    if (d.y != 0 && std::abs(d.x) <= tan_tol * std::abs(d.y)) ++n;
  }
  return n;
}

// filled (box-sized) without its outer 3 px.
cv::Mat Interior(const cv::Mat& filled) {
  cv::Mat inner;
  // Outside the box counts as outside the contour (erode's default border would keep it).
  cv::erode(filled, inner, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}), {-1, -1}, 1,
            cv::BORDER_CONSTANT, cv::Scalar(0));
  return inner;
}

// The standard deviation of grey over inner (both box-sized); 0 when inner is empty.
double InteriorStd(const cv::Mat& grey_box, const cv::Mat& inner) {
  if (cv::countNonZero(inner) == 0) return 0.0;
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey_box, mean, stddev, inner);
  return stddev[0];
}

// sqrt(var r + var g) of the chromaticity (r, g) = (R, G) / (R + G + B) over the pixels of
// inner with R + G + B >= kMinChromaSum (a darker pixel's chromaticity is mostly noise);
// 0 when there are none. Shading scales R, G and B alike and leaves (r, g) as it was.
constexpr double kMinChromaSum = 30.0;
double InteriorChromaStd(const cv::Mat& bgr_box, const cv::Mat& inner) {
  cv::Mat bgr;
  bgr_box.convertTo(bgr, CV_32F);
  std::vector<cv::Mat> c;
  cv::split(bgr, c);
  const cv::Mat sum = c[0] + c[1] + c[2];
  const cv::Mat use = inner & (sum >= kMinChromaSum);
  if (cv::countNonZero(use) == 0) return 0.0;
  cv::Scalar mean_r, std_r, mean_g, std_g;
  cv::meanStdDev(c[2] / cv::max(sum, 1.0), mean_r, std_r, use);
  cv::meanStdDev(c[1] / cv::max(sum, 1.0), mean_g, std_g, use);
  return std::hypot(std_r[0], std_g[0]);
}

// True when the polygon is convex with 3..max_vertices corners.
bool IsConvexWithAtMost(const std::vector<cv::Point>& polygon, int max_vertices) {
  return polygon.size() >= 3 && static_cast<int>(polygon.size()) <= max_vertices &&
         cv::isContourConvex(polygon);
}

// True when the contour, simplified, is a convex polygon of at most max_vertices corners
// (a poster's frame seen in perspective: four).
bool IsSimpleConvexOutline(const std::vector<cv::Point>& contour, int max_vertices) {
  return IsConvexWithAtMost(Simplified(contour), max_vertices);
}

// SplitRule's test for a contour that joins no cluster region (see apart_max_vertices).
// bgr_box may be empty (no colour: the chroma alternative is off).
bool KeepsApart(const std::vector<cv::Point>& contour, const cv::Mat& grey_box,
                const cv::Mat& bgr_box, const cv::Mat& filled, const SplitRule& rule) {
  if (rule.apart_max_vertices > 0 || rule.apart_upright_tol_deg > 0.0) {
    const std::vector<cv::Point> polygon = Simplified(contour);
    if (rule.apart_max_vertices > 0 && !IsConvexWithAtMost(polygon, rule.apart_max_vertices))
      return false;
    if (rule.apart_upright_tol_deg > 0.0 && UprightSides(polygon, rule.apart_upright_tol_deg) < 2)
      return false;
  }
  const bool grey_test = rule.apart_min_interior_std > 0.0;
  const bool chroma_test = rule.apart_min_interior_chroma_std > 0.0;
  if (!grey_test && !chroma_test) return true;
  const cv::Mat inner = Interior(filled);
  if (grey_test && InteriorStd(grey_box, inner) >= rule.apart_min_interior_std) return true;
  return chroma_test && !bgr_box.empty() &&
         InteriorChromaStd(bgr_box, inner) >= rule.apart_min_interior_chroma_std;
}

void SplitContours(const cv::Mat& grey, const cv::Mat& bgr, const cv::Mat& cluster_mask,
                   const std::vector<cv::KeyPoint>& keypoints,
                   const std::vector<std::vector<cv::Point>>& contours, const SplitRule& rule,
                   cv::Mat* joined, cv::Mat* apart) {
  *joined = cluster_mask.clone();
  *apart = cv::Mat::zeros(cluster_mask.size(), CV_8U);
  for (const auto& contour : contours) {
    const cv::Rect box =
        cv::boundingRect(contour) & cv::Rect(0, 0, cluster_mask.cols, cluster_mask.rows);
    if (box.empty()) continue;
    cv::Mat filled = cv::Mat::zeros(box.size(), CV_8U);
    cv::drawContours(filled, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255),
                     cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX, -box.tl());
    const int area = cv::countNonZero(filled);
    if (area == 0) continue;
    cv::Mat covered;
    cv::bitwise_and(filled, cluster_mask(box), covered);
    const int on_clusters = cv::countNonZero(covered);
    bool join = on_clusters >= rule.attach_frac * area;
    if (!join && rule.texture_frac > 0.0 && on_clusters > 0 &&
        ShortSide(contour) >= 2.0 * rule.radius_px &&
        (rule.max_vertices == 0 || IsSimpleConvexOutline(contour, rule.max_vertices))) {
      int inside = 0;
      cv::Mat texture = cv::Mat::zeros(box.size(), CV_8U);  // disks of the keypoints inside
      const int r = std::max(1, static_cast<int>(std::lround(rule.radius_px)));
      for (const cv::KeyPoint& k : keypoints) {
        const cv::Point p(static_cast<int>(std::lround(k.pt.x)) - box.x,
                          static_cast<int>(std::lround(k.pt.y)) - box.y);
        if (p.x >= 0 && p.y >= 0 && p.x < box.width && p.y < box.height &&
            filled.at<unsigned char>(p) != 0) {
          ++inside;
          cv::circle(texture, p, r, cv::Scalar(255), cv::FILLED, cv::LINE_8);
        }
      }
      if (inside >= rule.min_keypoints) {
        cv::bitwise_and(filled, texture, covered);
        join = cv::countNonZero(covered) >= rule.texture_frac * area;
      }
    }
    if (!join && (!rule.keep_apart || on_clusters > rule.apart_max_cluster_frac * area ||
                  !KeepsApart(contour, grey(box), bgr.empty() ? bgr : bgr(box), filled, rule)))
      continue;
    cv::Mat target = join ? (*joined)(box) : (*apart)(box);
    target |= filled;
  }
  apart->setTo(0, *joined);
}

}  // namespace

Candidates ComputeCandidates(const cv::Mat& grey, const DetectorOptions& options,
                             StageTimings* timings) {
  return ComputeCandidates(grey, cv::Mat(), options, timings);
}

Candidates ComputeCandidates(const cv::Mat& grey, const cv::Mat& bgr,
                             const DetectorOptions& options, StageTimings* timings) {
  assert(!grey.empty() && grey.type() == CV_8UC1);
  assert(bgr.empty() || (bgr.type() == CV_8UC3 && bgr.size() == grey.size()));
  assert(!options.Validate().has_value());
  StageTimings local;
  StageTimings& t = timings != nullptr ? *timings : local;
  Candidates out;

  auto t0 = Clock::now();
  if (std::min(grey.rows, grey.cols) >= kMinSiftSide) {
    features::DetectSift(grey, options.sift, &out.keypoints, &out.descriptors);
  }
  if (out.descriptors.empty()) out.descriptors.create(0, 128, CV_32F);
  t.sift_ms = MsSince(t0);

  t0 = Clock::now();
  const double link_px = options.cluster_link_frac * grey.cols;
  const auto clusters = ClusterKeypoints(out.keypoints, link_px, options.min_cluster_keypoints,
                                         options.cluster_core_neighbours);
  out.num_clusters = static_cast<int>(clusters.size());
  out.cluster_mask =
      ClusterRegionMask(out.keypoints, clusters, options.hull_margin_px, grey.size());
  t.clusters_ms = MsSince(t0);

  t0 = Clock::now();
  ContourRegions contours = FilledContours(grey, bgr, options);
  out.contour_mask = contours.mask;
  out.num_contours = contours.count;
  t.contours_ms = MsSince(t0);

  t0 = Clock::now();
  if (options.candidate_form == CandidateForm::kUnion) {
    out.feature_mask = out.cluster_mask | out.contour_mask;
    LabelComponents(out.feature_mask, 0.0, out.labels, out.regions);
  } else {
    cv::Mat joined, apart;
    SplitContours(
        grey, bgr, out.cluster_mask, out.keypoints, contours.contours,
        {options.contour_attach_frac, options.contour_texture_frac, options.min_cluster_keypoints,
         link_px, options.contour_texture_max_vertices, options.contour_only_candidates,
         options.contour_only_max_vertices, options.contour_only_upright_tol_deg,
         options.contour_only_min_interior_std, options.contour_only_min_interior_chroma_std,
         options.contour_only_max_cluster_frac},
        &joined, &apart);
    // Cluster regions with the contours that joined them, then the other contours'
    // pieces (small leftovers dropped), labelled after them.
    LabelComponents(joined, 0.0, out.labels, out.regions);
    cv::Mat apart_labels;
    std::vector<Candidate> apart_regions;
    if (options.contour_only_candidates) {
      LabelComponents(apart, options.min_contour_area_px, apart_labels, apart_regions);
    }
    const int offset = static_cast<int>(out.regions.size());
    if (!apart_regions.empty()) {
      // joined and apart are disjoint: apart's labels go after joined's.
      cv::Mat shifted = apart_labels + offset;
      shifted.copyTo(out.labels, apart_labels > 0);
      for (auto& r : apart_regions) out.regions.push_back(std::move(r));
    }
    out.feature_mask = out.labels > 0;
  }
  for (size_t i = 0; i < out.keypoints.size(); ++i) {
    const cv::Point2f& p = out.keypoints[i].pt;
    const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, grey.cols - 1);
    const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, grey.rows - 1);
    const int label = out.labels.at<int>(y, x);
    if (label > 0) out.regions[label - 1].keypoint_indices.push_back(static_cast<int>(i));
  }
  t.components_ms = MsSince(t0);
  return out;
}

}  // namespace salsa::saliency
