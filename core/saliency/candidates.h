// Visual-feature and background candidates (paper §2.1, Fig. 2).
#pragma once

#include <opencv2/core.hpp>

#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"

namespace salsa::saliency {

// SIFT keypoints and descriptors on grey; keypoint clusters (link distance
// cluster_link_frac × width, >= min_cluster_keypoints) as convex hulls grown by
// hull_margin_px; filled outer Canny contours inside the area bounds. The
// visual-feature candidates are the 8-connected components of (cluster regions ∪
// filled contours); the background candidate is every other pixel.
// grey: CV_8UC1, not empty (asserted; FeatureDetector::Detect checks its input).
// options must be valid. Images smaller than kMinSiftSide on a side get no keypoints.
// timings (optional): fills sift_ms, clusters_ms, contours_ms, components_ms.
Candidates ComputeCandidates(const cv::Mat& grey, const DetectorOptions& options,
                             StageTimings* timings = nullptr);

inline constexpr int kMinSiftSide = 16;  // px; SIFT is not run on smaller images

}  // namespace salsa::saliency
