// libFuzzer target: image input through the salient-feature detector. The
// input is an encoded image (PNG, JPEG, BMP, PPM: what `salsa detect` reads);
// whatever decodes to at most 96 x 96 pixels goes through
// FeatureDetector::Detect with the default options, as BGR and, when stored so,
// as grey or BGRA. Nothing may throw or assert.
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/saliency/feature_detector.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)quiet;
  static const salsa::saliency::FeatureDetector detector{salsa::saliency::DetectorOptions{}};
  const std::vector<std::uint8_t> bytes(data, data + size);
  cv::Mat image, as_stored;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_COLOR);
    as_stored = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    return 0;  // a decoder's refusal is the caller's bad input, not the detector's
  }
  if (image.empty() || image.cols > 96 || image.rows > 96) return 0;
  (void)detector.Detect(image);
  // Grey and BGRA as stored (the detector's other documented inputs).
  const int type = as_stored.type();
  if (type == CV_8UC1 || type == CV_8UC4) (void)detector.Detect(as_stored);
  return 0;
}
