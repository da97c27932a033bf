// FeatureKeypoints: one selected feature's left-image SIFT keypoints, the stereo input.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace salsa::stereo {

// The harness adapts a saliency SalientFeature to this, so stereo does not
// depend on the detector. descriptors: CV_32F, one 128-float row per keypoint,
// in keypoint order.
//
// The region (bbox, mask, image_size) is optional: the region modes of
// StereoOptions::feature_point and border_margin_px use it when it is given (a
// non-empty bbox), and fall back to the keypoints alone when it is not.
struct FeatureKeypoints {
  int feature_index = -1;               // index of the feature in the frame's detection
  std::vector<cv::KeyPoint> keypoints;  // left image, pixels
  cv::Mat descriptors;
  cv::Rect bbox;        // the feature's region in the left image, pixels (empty: none)
  cv::Mat mask;         // CV_8U, bbox-local, non-zero inside (empty: the whole bbox)
  cv::Size image_size;  // of the left image, pixels (empty: unknown, no border test)
};

}  // namespace salsa::stereo
