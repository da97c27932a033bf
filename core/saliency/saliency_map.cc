#include "core/saliency/saliency_map.h"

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
  cv::Mat saliency = debug != nullptr ? uniformity.combined.clone() : uniformity.combined;
  cv::multiply(saliency, entropy.combined, saliency);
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

}  // namespace salsa::saliency
