// Greedy placement of text labels beside points so that no two overlap: each
// label in turn tries offsets around its point, nearest first (right-below,
// right, right-above, above, left-above, left, left-below, below, then the same
// farther out), and takes the first whose rectangle lies inside the bounds and
// overlaps neither a label already placed nor a reserved rectangle (a mark that
// must stay visible). When none is free it takes the one overlapping least.
// Deterministic: the result depends only on the inputs and their order.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace salsa::harness::figure {

struct LabelRequest {
  cv::Point2d anchor;  // the point labelled, image pixels
  cv::Size size;       // the label's box, e.g. getTextSize's size plus the baseline
};

struct PlacedLabel {
  cv::Rect box;        // where the label goes
  bool moved = false;  // placed beyond the nearest ring: draw a leader line to the anchor
};

// Offsets are tried in kLabelRings rings, kLabelGapPx + ring · kLabelRingStepPx
// from the anchor. One result per request, in order.
inline constexpr int kLabelRings = 5;
inline constexpr int kLabelGapPx = 6;
inline constexpr int kLabelRingStepPx = 14;
std::vector<PlacedLabel> PlaceLabels(const std::vector<LabelRequest>& requests,
                                     const cv::Rect& bounds,
                                     const std::vector<cv::Rect>& reserved = {});

// The point of `box` nearest `anchor` (for the leader line).
cv::Point2d NearestPointOnBox(const cv::Rect& box, const cv::Point2d& anchor);

}  // namespace salsa::harness::figure
