#include "core/saliency/feature_detector.h"

#include <chrono>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/saliency/candidates.h"
#include "core/saliency/saliency_map.h"
#include "core/saliency/selection.h"

namespace salsa::saliency {
namespace {

DetectorOptions Checked(const DetectorOptions& options) {
  if (auto error = options.Validate()) throw std::invalid_argument(*error);
  return options;
}

}  // namespace

FeatureDetector::FeatureDetector(const DetectorOptions& options) : options_(Checked(options)) {}

DetectionResult FeatureDetector::Detect(const cv::Mat& image, DetectionDebug* debug) const {
  const auto t0 = std::chrono::steady_clock::now();
  if (image.empty()) throw std::invalid_argument("FeatureDetector::Detect: the image is empty");
  if (image.depth() != CV_8U) {
    throw std::invalid_argument(
        "FeatureDetector::Detect: the image must be 8-bit (CV_8U), got depth " +
        std::to_string(image.depth()));
  }
  cv::Mat bgr, grey;
  switch (image.channels()) {
    case 1:
      grey = image;
      cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
      break;
    case 3:
      bgr = image;
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
      cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
      break;
    default:
      throw std::invalid_argument(
          "FeatureDetector::Detect: the image must have 1, 3 or 4 channels, got " +
          std::to_string(image.channels()));
  }

  StageTimings timings;
  Candidates candidates = ComputeCandidates(grey, bgr, options_, &timings);
  const cv::Mat saliency =
      ComputeSaliencyMap(bgr, candidates.feature_mask, options_, &timings, debug);
  DetectionResult result = SelectCandidates(candidates, saliency, options_, &timings);
  timings.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  result.timings = timings;
  if (debug != nullptr) debug->candidates = std::move(candidates);
  return result;
}

}  // namespace salsa::saliency
