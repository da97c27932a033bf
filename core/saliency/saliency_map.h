// The saliency map (paper §4.1): S = U_combined ⊙ E_combined, divided by its
// maximum; or, for the ablations of DetectorOptions::saliency_source, one of
// the two maps alone or an OpenCV saliency method.
#pragma once

#include <opencv2/core.hpp>

#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"

namespace salsa::saliency {

// bgr: CV_8UC3, not empty; feature_mask: CV_8U of the same size, non-zero on the
// visual-feature candidates (Candidates::feature_mask). options must be valid.
// Returns CV_32F in [0, 1] (all 0 when no pixel is both uniform and entropic).
// U and E are computed whatever the source (debug holds them either way).
// timings (optional): fills hsv_ms, uniformity_ms, entropy_ms, saliency_ms.
// debug (optional): fills the HSV channels and every uniformity and entropy map;
// without it no per-channel uniformity map is computed.
cv::Mat ComputeSaliencyMap(const cv::Mat& bgr, const cv::Mat& feature_mask,
                           const DetectorOptions& options, StageTimings* timings = nullptr,
                           DetectionDebug* debug = nullptr);

// An OpenCV static saliency map of bgr (CV_8UC3), resized to its size and
// scaled to [0, 1] (CV_32F; all 0 when the method fails or the map is flat).
// source: kSpectralResidual or kFineGrained (asserted).
cv::Mat OpenCvSaliencyMap(const cv::Mat& bgr, SaliencySource source);

}  // namespace salsa::saliency
