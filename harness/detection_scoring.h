// Scores one frame's detection against the simulator's object-id mask: adapts
// a saliency::DetectionResult and a sim::StereoFrame to the detection metrics
// (metrics/detection_metrics.h). Shared by `run` and `detect-eval`.
#pragma once

#include "core/saliency/detection_types.h"
#include "harness/metrics/detection_metrics.h"
#include "sim/frame.h"

namespace salsa::harness {

// Adds the frame's selected features and its candidate funnel to `acc`.
FrameDetection ScoreDetection(DetectionAccumulator& acc, const saliency::DetectionResult& result,
                              const sim::StereoFrame& frame);

// The feature object (index into World::features) behind most of a feature's
// pixels, or -1 when fewer than `min_overlap_frac` of them are on one object.
int TruthObjectOf(const saliency::SalientFeature& feature, const cv::Mat& object_ids,
                  double min_overlap_frac = 0.5);

}  // namespace salsa::harness
