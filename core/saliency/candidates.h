// Visual-feature and background candidates (paper §2.1, Fig. 2).
#pragma once

#include <opencv2/core.hpp>

#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"

namespace salsa::saliency {

// SIFT keypoints and descriptors on grey (options.sift); keypoint clusters
// (link distance cluster_link_frac × width, core points with at least
// cluster_core_neighbours neighbours, >= min_cluster_keypoints) as convex hulls
// grown by hull_margin_px; filled Canny contours (every outline by default, the
// outer ones with ContourLevels::kOuter) inside the area bounds. With the
// default CandidateForm::kSplit a filled contour joins the cluster regions that
// cover at least contour_attach_frac of it, and the visual-feature candidates
// are the 8-connected components of those; a contour that joins none is a
// candidate of its own (clusters cut out) only with contour_only_candidates and
// when it passes the frame rules (contour_only_max_vertices, _upright_tol_deg,
// _min_interior_std or _min_interior_chroma_std, _max_cluster_frac), background otherwise. With
// kUnion (the paper) the candidates are the components of (cluster regions ∪ filled contours). The
// background candidate is every other pixel. grey: CV_8UC1, not empty (asserted;
// FeatureDetector::Detect checks its input). options must be valid. Images smaller than
// kMinSiftSide on a side get no keypoints. timings (optional): fills sift_ms, clusters_ms,
// contours_ms, components_ms.
Candidates ComputeCandidates(const cv::Mat& grey, const DetectorOptions& options,
                             StageTimings* timings = nullptr);

// The same with the colour image (CV_8UC3 BGR, grey's size), which canny_colour and the
// frame rule contour_only_min_interior_chroma_std use; an empty bgr leaves both off, as above.
Candidates ComputeCandidates(const cv::Mat& grey, const cv::Mat& bgr,
                             const DetectorOptions& options, StageTimings* timings = nullptr);

inline constexpr int kMinSiftSide = 16;  // px; SIFT is not run on smaller images

}  // namespace salsa::saliency
