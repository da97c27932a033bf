// RightFeatures: SIFT keypoints and descriptors of the right image.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/features/sift.h"

namespace salsa::stereo {

struct RightFeatures {
  std::vector<cv::KeyPoint> keypoints;  // right image, pixels
  cv::Mat descriptors;                  // CV_32F, one 128-float row per keypoint
};

// SIFT on the whole right image, with `sift`'s settings (the detector's, so
// both images find the same points). Independent of the left detection, so a
// caller may run it in parallel with it. Asserts a non-empty CV_8UC1 image and
// valid options.
RightFeatures ComputeRightFeatures(const cv::Mat& right_grey,
                                   const features::SiftOptions& sift = {});

// The right image's search region for a set of left features: the union of
// their bounding boxes, widened to the left by max_disparity_px (a right match
// lies at u - d) and grown by margin_px on every side (SIFT needs context
// around a keypoint), clipped to the image. Empty when there are no boxes.
cv::Rect RightSearchRegion(const std::vector<cv::Rect>& left_boxes, cv::Size image,
                           double max_disparity_px, int margin_px = 24);

// SIFT on `region` of the right image only (keypoints in full-image pixels):
// the stereo measurement never looks elsewhere, and it costs a fraction of a
// full-image SIFT. An empty region gives no keypoints.
RightFeatures ComputeRightFeatures(const cv::Mat& right_grey, const cv::Rect& region,
                                   const features::SiftOptions& sift = {});

}  // namespace salsa::stereo
