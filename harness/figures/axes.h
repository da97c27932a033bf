// Metric axes around a north-up map (the run's map figure, the render's scan):
// tick marks and labels in metres along the map's bottom and left edges, light
// grid lines at the ticks over the map, the axis titles "x (m)" / "y (m)", and
// a marker at the world origin (0, 0). Deterministic, LINE_AA, Hershey fonts.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "harness/figures/figure_style.h"

namespace salsa::harness::figure {

// The margin a map needs beside it for its axes: tick labels and the axis
// title left of the map, and below it.
inline constexpr int kAxisLeftPx = 72;
inline constexpr int kAxisBottomPx = 46;

inline const cv::Scalar kOrigin{0, 0, 0};  // origin crosshair (black, white halo)

// Where a north-up map lies in an image: `rect` shows world x in
// [min_x_m, min_x_m + rect.width / px_per_m] and world y down from max_y_m.
struct MapFrame {
  cv::Rect rect;
  double min_x_m = 0.0, max_y_m = 0.0;
  double px_per_m = 1.0;  // > 0

  double MaxXM() const { return min_x_m + rect.width / px_per_m; }
  double MinYM() const { return max_y_m - rect.height / px_per_m; }
  // Image pixel (x right, y down, pixel centres at integers) of a world point.
  cv::Point2d ToPixel(const Eigen::Vector2d& p_world) const;
};

// The ticks along x and y: NiceTicks over the frame's extent with about one
// tick per 100 px (at least 2 intervals), so labels never crowd.
Ticks XTicks(const MapFrame& f);
Ticks YTicks(const MapFrame& f);

// Light grid lines at every tick across the map, blended so the cells under
// them stay readable (draw after the grid cells, before paths and marks).
void DrawAxisGridLines(cv::Mat& img, const MapFrame& f);

// Tick marks and labels (metres) along the bottom and left edges, outside the
// map, and the axis titles; needs kAxisLeftPx left of and kAxisBottomPx below
// f.rect inside img.
void DrawMapAxes(cv::Mat& img, const MapFrame& f);

// A crosshair with a white halo and the label "0,0" above right of it at the
// world origin, when (0, 0) is inside the frame; returns whether it was drawn.
bool DrawOriginMarker(cv::Mat& img, const MapFrame& f);
// The pixels the origin marker and its label cover; empty when it is not drawn.
cv::Rect OriginMarkerBounds(const MapFrame& f);

}  // namespace salsa::harness::figure
