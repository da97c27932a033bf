#include "core/features/sift.h"

#include <cassert>
#include <opencv2/features2d.hpp>

#include "core/options_message.h"

namespace salsa::features {

using core::Closed;
using core::OpenLow;
using core::OutOfRange;

std::optional<std::string> SiftOptions::Validate(const std::string& prefix) const {
  return core::FirstError(
      {OutOfRange(prefix + "nfeatures", nfeatures, Closed(0, 100000)),
       OutOfRange(prefix + "octave_layers", octave_layers, Closed(1, 10)),
       OutOfRange(prefix + "contrast_threshold", contrast_threshold, Closed(0, 10)),
       OutOfRange(prefix + "edge_threshold", edge_threshold, OpenLow(0, 1000)),
       OutOfRange(prefix + "sigma", sigma, Closed(0.1, 10))});
}

void DetectSift(const cv::Mat& grey, const SiftOptions& options,
                std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) {
  assert(!grey.empty() && grey.type() == CV_8UC1);
  assert(!options.Validate());
  const cv::Ptr<cv::SIFT> sift =
      cv::SIFT::create(options.nfeatures, options.octave_layers, options.contrast_threshold,
                       options.edge_threshold, options.sigma);
  sift->detectAndCompute(grey, cv::noArray(), *keypoints, *descriptors);
  if (descriptors->empty()) descriptors->create(0, 128, CV_32F);
}

}  // namespace salsa::features
