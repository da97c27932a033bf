// Selection of visual-feature candidates (paper §4.2, Fig. 15).
#pragma once

#include <opencv2/core.hpp>

#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"

namespace salsa::saliency {

// For each candidate R: s_in = mean saliency over R, s_out = mean over the ring
// dilate(R, ring_px) \ R (elliptic kernel, clipped to the image; 0 when empty).
// R is selected when s_in >= min_contrast_ratio · s_out, s_in >= min_saliency and
// at least min_surround_frac of its unclipped ring lies inside the image.
// Selected candidates become SalientFeatures with their keypoints, descriptors and
// outer contour.
//
// saliency: image-sized, CV_32F in [0, 1] or CV_8U (read as value / 255) — the
// paper's map or any other (the harness's baselines use the same rule on
// OpenCV's saliency maps). Throws std::invalid_argument on another size or type.
// Fills features, candidates, num_candidates, num_selected and num_keypoints
// (result.timings stays 0). timings (optional): fills selection_ms.
DetectionResult SelectCandidates(const Candidates& candidates, const cv::Mat& saliency,
                                 const DetectorOptions& options, StageTimings* timings = nullptr);

}  // namespace salsa::saliency
