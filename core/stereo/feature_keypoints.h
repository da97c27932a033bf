// FeatureKeypoints: one selected feature's left-image SIFT keypoints, the stereo input.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace salsa::stereo {

// The harness adapts a saliency SalientFeature to this, so stereo does not
// depend on the detector. descriptors: CV_32F, one 128-float row per keypoint,
// in keypoint order.
struct FeatureKeypoints {
  int feature_index = -1;               // index of the feature in the frame's detection
  std::vector<cv::KeyPoint> keypoints;  // left image, pixels
  cv::Mat descriptors;
};

}  // namespace salsa::stereo
