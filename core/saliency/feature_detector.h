// FeatureDetector: the paper's salient visual-feature detector (§2–4) on one image.
//
//   ComputeCandidates (§2.1) -> ComputeSaliencyMap (§2.2–4.1) -> SelectCandidates (§4.2)
//
// Each stage is also a public function (candidates.h, saliency_map.h,
// selection.h), so a caller can run the same candidates and selection rule on
// another saliency map.
#pragma once

#include <opencv2/core.hpp>

#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"

namespace salsa::saliency {

class FeatureDetector {
 public:
  // Throws std::invalid_argument with Validate()'s message when options are invalid.
  explicit FeatureDetector(const DetectorOptions& options);

  // image: CV_8UC3 (BGR), CV_8UC4 (BGRA, alpha ignored) or CV_8UC1 (grey, taken
  // as a colourless BGR image: hue undefined everywhere, S = 0).
  // Throws std::invalid_argument for an empty image, another depth or another
  // channel count. Any size is accepted; small images simply give no features.
  // debug: when non-null, filled with the candidates and every intermediate map;
  // when null nothing beyond the result is computed. result.timings holds every
  // stage's wall-clock time and total_ms, the whole call.
  DetectionResult Detect(const cv::Mat& image, DetectionDebug* debug = nullptr) const;

  const DetectorOptions& options() const { return options_; }

 private:
  DetectorOptions options_;
};

}  // namespace salsa::saliency
