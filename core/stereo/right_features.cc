#include "core/stereo/right_features.h"

#include <cassert>
#include <opencv2/features2d.hpp>

namespace salsa::stereo {

RightFeatures ComputeRightFeatures(const cv::Mat& right_grey, const SiftOptions& sift) {
  assert(!right_grey.empty() && right_grey.type() == CV_8UC1);
  assert(!sift.Validate());
  const cv::Ptr<cv::SIFT> detector =
      cv::SIFT::create(sift.max_features, sift.octave_layers, sift.contrast_threshold,
                       sift.edge_threshold, sift.sigma);
  RightFeatures out;
  detector->detectAndCompute(right_grey, cv::noArray(), out.keypoints, out.descriptors);
  if (out.descriptors.empty()) out.descriptors.create(0, 128, CV_32F);
  return out;
}

}  // namespace salsa::stereo
