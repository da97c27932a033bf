// SiftOptions: the settings of cv::SIFT, one set for both images of a stereo
// pair: the detector's candidates on the left image and the stereo matcher's
// keypoints on the right use the same settings, so both sides find the same
// points (the scenario's detector.sift_* keys). DetectSift runs it.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace salsa::features {

struct SiftOptions {
  int nfeatures = 0;                 // count; keep the n best keypoints, 0 = all
  int octave_layers = 3;             // layers per octave
  double contrast_threshold = 0.04;  // DoG contrast threshold (OpenCV's scale)
  double edge_threshold = 10.0;      // principal-curvature ratio to reject edge responses
  double sigma = 1.6;                // px; Gaussian sigma of octave 0

  // nullopt when valid, otherwise a message naming the first broken field as
  // `prefix` + its name ("sift_sigma must be in [0.1, 10] (got 0)").
  std::optional<std::string> Validate(const std::string& prefix = "sift_") const;
};

// SIFT keypoints and their 128-float descriptors (one row each) on an 8-bit
// grey image; `descriptors` is 0×128 CV_32F when there are none.
void DetectSift(const cv::Mat& grey, const SiftOptions& options,
                std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors);

}  // namespace salsa::features
