// fig15_selected.png: every visual-feature candidate outlined on the saliency
// map, green when kept, red when dropped (paper §4.2), each labelled
// "s_in/s_out r=ratio", with a caption saying what those numbers are and the
// thresholds that decided, and the saliency colour bar.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"
#include "harness/io/stage_figure.h"

namespace salsa::harness {

// "0.26/0.10 r=2.6" ("r>99" above 99, as when the ring's saliency is 0).
std::string CandidateLabel(const saliency::ScoredCandidate& candidate);

// Where each label goes (one per box, in order): just above its box at the
// left, else above at the right, inside at the top, just below; the first that
// stays inside `image` and overlaps no label placed before it (else the one
// overlapping least). `sizes` are the labels' boxes.
std::vector<cv::Rect> PlaceCandidateLabels(const std::vector<cv::Rect>& boxes,
                                           const std::vector<cv::Size>& sizes, cv::Size image);

// The caption of fig15 with the options' thresholds and the counts.
StageCaption SelectionCaption(const saliency::DetectionResult& result,
                              const saliency::DetectorOptions& options);

// The figure: StageFigure of the annotated saliency map (CV_32F [0, 1]).
cv::Mat DrawSelectionFigure(const saliency::DetectionResult& result, const cv::Mat& saliency,
                            const saliency::DetectorOptions& options);

}  // namespace salsa::harness
