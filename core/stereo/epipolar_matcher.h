// Descriptor matching of left keypoints to right keypoints along image rows.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/stereo/row_index.h"
#include "core/stereo/stereo_options.h"

namespace salsa::stereo {

struct StereoMatch {
  int left = -1;              // row of the left keypoints / descriptors
  int right = -1;             // row of the right keypoints / descriptors
  double disparity_px = 0.0;  // u_left - u_right
  double distance = 0.0;      // L2 descriptor distance
};

// Accepted disparities d = u_left - u_right, inclusive.
struct DisparityWindow {
  double min_px = 0.0;
  double max_px = 0.0;
};

// Right-image keypoints with descriptors and their row index.
struct RightView {
  const std::vector<cv::KeyPoint>& keypoints;
  const cv::Mat& descriptors;
  const RowIndex& index;
};

// For each left keypoint: the candidates within max_row_diff_px rows and the
// disparity window; the nearest two by descriptor distance; kept when the
// nearest is within max_descriptor_distance and passes the ratio test (a lone
// candidate passes when accept_single_candidate). With unique_right_matches a
// right keypoint keeps only its nearest left keypoint. `num_with_candidates`
// (may be null) receives how many left keypoints had at least one candidate.
// Matches come out in left-keypoint order.
std::vector<StereoMatch> MatchAlongRows(const std::vector<cv::KeyPoint>& left_keypoints,
                                        const cv::Mat& left_descriptors, const RightView& right,
                                        const StereoOptions& options, DisparityWindow window,
                                        int* num_with_candidates);

}  // namespace salsa::stereo
