#include "core/saliency/saliency_map.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/saliency.hpp>

#include <cassert>
#include <chrono>

#include "core/saliency/entropy.h"
#include "core/saliency/hsv.h"
#include "core/saliency/uniformity.h"

namespace salsa::saliency {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

cv::Mat ComputeSaliencyMap(const cv::Mat& bgr, const cv::Mat& feature_mask,
                           const DetectorOptions& options, StageTimings* timings,
                           DetectionDebug* debug) {
  assert(!bgr.empty() && bgr.type() == CV_8UC3);
  assert(feature_mask.size() == bgr.size() && feature_mask.type() == CV_8U);
  StageTimings local;
  StageTimings& t = timings != nullptr ? *timings : local;

  auto t0 = Clock::now();
  const HsvImage hsv = ToHsv(bgr, options.min_saturation_for_hue, options.parallel);
  t.hsv_ms = MsSince(t0);

  t0 = Clock::now();
  UniformityMaps uniformity = ComputeUniformity(hsv, feature_mask, options, debug != nullptr);
  t.uniformity_ms = MsSince(t0);

  t0 = Clock::now();
  EntropyMaps entropy = ComputeEntropy(hsv, options, debug != nullptr);
  t.entropy_ms = MsSince(t0);

  t0 = Clock::now();
  // In place unless the debug maps need U_combined kept (fewer fresh buffers: page
  // faults on new large buffers cost more than the arithmetic).
  cv::Mat saliency;
  switch (options.saliency_source) {
    case SaliencySource::kPaper:
      saliency = debug != nullptr ? uniformity.combined.clone() : uniformity.combined;
      cv::multiply(saliency, entropy.combined, saliency);
      break;
    case SaliencySource::kUniformity:
      saliency = uniformity.combined.clone();
      break;
    case SaliencySource::kEntropy:
      saliency = entropy.combined.clone();
      break;
    case SaliencySource::kSpectralResidual:
    case SaliencySource::kFineGrained:
      saliency = OpenCvSaliencyMap(bgr, options.saliency_source);
      break;
  }
  double mx = 0.0;
  cv::minMaxLoc(saliency, nullptr, &mx);
  if (mx > 0.0) saliency *= 1.0 / mx;
  t.saliency_ms = MsSince(t0);

  if (debug != nullptr) {
    debug->hue_deg = hsv.hue_deg;
    debug->sat = hsv.sat;
    debug->val = hsv.val;
    debug->hue_defined = hsv.hue_defined;
    debug->uniformity_feature = uniformity.feature;
    debug->uniformity_background = uniformity.background;
    debug->uniformity_combined = uniformity.combined;
    debug->entropy = entropy.channel;
    debug->entropy_combined = entropy.combined;
    debug->saliency = saliency;
  }
  return saliency;
}

cv::Mat OpenCvSaliencyMap(const cv::Mat& bgr, SaliencySource source) {
  assert(source == SaliencySource::kSpectralResidual || source == SaliencySource::kFineGrained);
  cv::Ptr<cv::saliency::StaticSaliency> method;
  if (source == SaliencySource::kSpectralResidual)
    method = cv::saliency::StaticSaliencySpectralResidual::create();
  else
    method = cv::saliency::StaticSaliencyFineGrained::create();
  cv::Mat map;
  if (!method->computeSaliency(bgr, map) || map.empty()) return cv::Mat::zeros(bgr.size(), CV_32F);
  if (map.size() != bgr.size()) cv::resize(map, map, bgr.size());
  cv::Mat f;
  map.convertTo(f, CV_32F);
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(f, &lo, &hi);
  if (!(hi - lo > 1e-12)) return cv::Mat::zeros(bgr.size(), CV_32F);
  cv::Mat out = (f - lo) / (hi - lo);
  cv::max(out, 0.0, out);  // the affine map may round a hair below 0 or above 1
  cv::min(out, 1.0, out);
  return out;
}

}  // namespace salsa::saliency
