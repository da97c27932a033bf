// RightFeatures: SIFT keypoints and descriptors of the right image.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/stereo/stereo_options.h"

namespace salsa::stereo {

struct RightFeatures {
  std::vector<cv::KeyPoint> keypoints;  // right image, pixels
  cv::Mat descriptors;                  // CV_32F, one 128-float row per keypoint
};

// SIFT (cv::SIFT) on the whole right image, with `sift`'s settings. Independent
// of the left detection, so a caller may run it in parallel with it. Asserts a
// non-empty CV_8UC1 image and valid options.
RightFeatures ComputeRightFeatures(const cv::Mat& right_grey, const SiftOptions& sift = {});

}  // namespace salsa::stereo
