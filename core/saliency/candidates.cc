#include "core/saliency/candidates.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/saliency/contour_regions.h"
#include "core/saliency/keypoint_clusters.h"

namespace salsa::saliency {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

Candidates ComputeCandidates(const cv::Mat& grey, const DetectorOptions& options) {
  assert(!grey.empty() && grey.type() == CV_8UC1);
  assert(!options.Validate().has_value());
  Candidates out;

  auto t0 = Clock::now();
  if (std::min(grey.rows, grey.cols) >= kMinSiftSide) {
    cv::Ptr<cv::SIFT> sift =
        cv::SIFT::create(options.sift_nfeatures, options.sift_octave_layers,
                         options.sift_contrast_threshold, options.sift_edge_threshold,
                         options.sift_sigma);
    sift->detectAndCompute(grey, cv::noArray(), out.keypoints, out.descriptors);
  }
  if (out.descriptors.empty()) out.descriptors.create(0, 128, CV_32F);
  out.sift_ms = MsSince(t0);

  t0 = Clock::now();
  const double link_px = options.cluster_link_frac * grey.cols;
  const auto clusters = ClusterKeypoints(out.keypoints, link_px, options.min_cluster_keypoints);
  out.num_clusters = static_cast<int>(clusters.size());
  out.cluster_mask = ClusterRegionMask(out.keypoints, clusters, options.hull_margin_px, grey.size());
  out.clusters_ms = MsSince(t0);

  t0 = Clock::now();
  ContourRegions contours = FilledContours(grey, options);
  out.contour_mask = contours.mask;
  out.num_contours = contours.count;
  out.contours_ms = MsSince(t0);

  t0 = Clock::now();
  out.feature_mask = out.cluster_mask | out.contour_mask;
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(out.feature_mask, out.labels, stats, centroids, 8,
                                                 CV_32S);
  out.regions.resize(static_cast<size_t>(std::max(0, n - 1)));
  for (int k = 1; k < n; ++k) {
    Candidate& c = out.regions[k - 1];
    c.bbox = cv::Rect(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP),
                      stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    c.area_px = stats.at<int>(k, cv::CC_STAT_AREA);
    c.mask = out.labels(c.bbox) == k;
  }
  for (size_t i = 0; i < out.keypoints.size(); ++i) {
    const cv::Point2f& p = out.keypoints[i].pt;
    const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, grey.cols - 1);
    const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, grey.rows - 1);
    const int label = out.labels.at<int>(y, x);
    if (label > 0) out.regions[label - 1].keypoint_indices.push_back(static_cast<int>(i));
  }
  out.components_ms = MsSince(t0);
  return out;
}

}  // namespace salsa::saliency
