// depth_preview.png: a picture of a depth image a person can look at (depth.png
// itself is 16-bit millimetres, black in an ordinary viewer, and stays so: other
// tools read it). Depth is colour-mapped with cv::COLORMAP_TURBO over
// [0, kDepthPreviewMaxM] m (farther saturates at the far colour), black where
// there is no depth (inf, NaN, <= 0), with a colour bar labelled in metres at
// the right.
#pragma once

#include <opencv2/core.hpp>

namespace salsa::harness {

inline constexpr double kDepthPreviewMaxM = 10.0;

// depth_m: CV_32F metres (any size, may be empty). Returns CV_8UC3 BGR: the
// colour-mapped depth at its own size at the top-left (pixel (r, c) is depth
// (r, c)), then a kVerticalBarPanelPx-wide panel to its right with the colour
// bar and a "no depth" swatch; the height is at least kMinDepthPreviewHeightPx
// (white below a shorter image).
inline constexpr int kMinDepthPreviewHeightPx = 240;
cv::Mat DrawDepthPreview(const cv::Mat& depth_m);

// The colour of one depth (m) in the preview: black when not finite or <= 0.
cv::Vec3b DepthPreviewColour(float depth_m);

}  // namespace salsa::harness
