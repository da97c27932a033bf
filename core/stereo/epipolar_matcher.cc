#include "core/stereo/epipolar_matcher.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace salsa::stereo {
namespace {

// Eight independent partial sums, so the compiler can vectorise the loop
// without reassociating a single float sum (the result is still deterministic).
double SquaredDistance(const float* a, const float* b, int n) {
  float acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    for (int k = 0; k < 8; ++k) {
      const float d = a[i + k] - b[i + k];
      acc[k] += d * d;
    }
  }
  float s = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
  for (; i < n; ++i) {
    const float d = a[i] - b[i];
    s += d * d;
  }
  return s;
}

}  // namespace

std::vector<StereoMatch> MatchAlongRows(const std::vector<cv::KeyPoint>& left_keypoints,
                                        const cv::Mat& left_descriptors, const RightView& right,
                                        const StereoOptions& options, DisparityWindow window,
                                        int* num_with_candidates) {
  std::vector<StereoMatch> matches;
  int with_candidates = 0;
  if (!right.keypoints.empty() && !left_keypoints.empty()) {
    const int width = left_descriptors.cols;
    const double max_d2 = options.max_descriptor_distance * options.max_descriptor_distance;
    const double ratio2 = options.ratio_test * options.ratio_test;
    std::vector<int> candidates;
    for (int l = 0; l < static_cast<int>(left_keypoints.size()); ++l) {
      const cv::Point2f& pl = left_keypoints[l].pt;
      right.index.Query(pl.y, options.max_row_diff_px, pl.x - window.max_px, pl.x - window.min_px,
                        &candidates);
      const float* dl = left_descriptors.ptr<float>(l);
      double best = std::numeric_limits<double>::infinity(), second = best;
      int best_r = -1, n = 0;
      for (int r : candidates) {
        const double d = pl.x - right.keypoints[r].pt.x;  // exact re-check of the window
        if (d < window.min_px || d > window.max_px) continue;
        ++n;
        const double dist2 = SquaredDistance(dl, right.descriptors.ptr<float>(r), width);
        if (dist2 < best) {
          second = best;
          best = dist2;
          best_r = r;
        } else if (dist2 < second) {
          second = dist2;
        }
      }
      if (n == 0) continue;
      ++with_candidates;
      if (best > max_d2) continue;
      if (n == 1 ? !options.accept_single_candidate : !(best < ratio2 * second)) continue;
      matches.push_back({l, best_r, pl.x - right.keypoints[best_r].pt.x, std::sqrt(best)});
    }
  }
  if (options.unique_right_matches && matches.size() > 1) {
    std::vector<StereoMatch> by_right = matches;
    std::sort(by_right.begin(), by_right.end(), [](const StereoMatch& a, const StereoMatch& b) {
      return a.right != b.right ? a.right < b.right : a.distance < b.distance;
    });
    std::vector<StereoMatch> kept;
    for (size_t i = 0; i < by_right.size(); ++i)
      if (i == 0 || by_right[i].right != by_right[i - 1].right) kept.push_back(by_right[i]);
    std::sort(kept.begin(), kept.end(),
              [](const StereoMatch& a, const StereoMatch& b) { return a.left < b.left; });
    matches = std::move(kept);
  }
  if (num_with_candidates) *num_with_candidates = with_candidates;
  return matches;
}

}  // namespace salsa::stereo
