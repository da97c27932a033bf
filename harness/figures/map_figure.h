// The map figure of a run, like the paper's Fig. 17/18: the laser grid the
// robot built, the true walls over it (a wall built twice shows as a black wall
// beside a blue one), the robot's paths, the landmarks with their 2σ ellipses,
// labels and true positions, loop closures, metric axes (x, y in metres along
// the bottom and left edges, light grid lines at the ticks, the world origin
// marked), a legend that explains every mark, a 1 m scale bar and a title.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "harness/figures/label_placement.h"

namespace salsa::harness {

struct MapLandmark {
  int id = -1;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // world frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // of position_m, m^2
  std::optional<Eigen::Vector2d> truth_position_m;       // the object it stands for
  // Drawn beside it: "L<id> <name>" names the true object it stands for; empty:
  // "L<id>", a landmark that stands for no true object (a false landmark).
  std::string label;
};

struct MapFigureInput {
  // CV_8U in the map_server convention (occupied 0, free 254, unknown 205;
  // other values drawn as their grey level). Grid layout: row 0 is the lowest
  // y, column 0 the lowest x; cell (r, c) covers
  // [origin_x_m + c·cell_m, +cell_m) × [origin_y_m + r·cell_m, +cell_m). May be empty.
  cv::Mat built_grid;
  double cell_m = 0.1;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  // The true map, same convention; its geometry may differ. Its occupied (0)
  // cells are blended in kTruthWall. May be empty.
  cv::Mat truth_grid;
  double truth_cell_m = 0.1;
  double truth_origin_x_m = 0.0;
  double truth_origin_y_m = 0.0;
  std::vector<geometry::Pose2> truth_path, estimated_path, dead_reckoning_path, smoothed_path;
  std::vector<MapLandmark> landmarks;
  std::vector<Eigen::Vector2d> truth_objects;  // every feature object's true (x, y): hollow squares
  std::vector<Eigen::Vector2d> loop_closures;  // robot positions at the loop closures: stars
  std::string title;
  int px_per_m = 60;  // map scale, >= 1 (asserted)
};

// Where the map lies in the figure. The world extent is the bounding box of
// both grids, every path pose, landmark (and its truth position), truth object
// and loop closure (non-finite values ignored), grown by kMapMarginM on each
// side; with nothing to bound, [0, 1] m × [0, 1] m grown likewise.
// The map is ceil(width_m · px_per_m) × ceil(height_m · px_per_m) pixels below
// a title strip, figure::kAxisLeftPx from the left edge (the y axis's tick
// labels and title) with figure::kAxisBottomPx below it (the x axis's); a
// legend panel (with the scale bar) sits to its right, as wide as its longest
// line needs (at least px_per_m + 20 for the scale bar).
// Should a side exceed kMaxMapSidePx (a diverged path far away), px_per_m is
// lowered until it fits.
inline constexpr double kMapMarginM = 0.5;
inline constexpr int kMaxMapSidePx = 4000;
struct MapFigureLayout {
  cv::Size image_size;
  cv::Rect map_rect;      // the map's pixels in the image
  double px_per_m = 0.0;  // the scale used
  double min_x_m = 0.0, max_x_m = 0.0, min_y_m = 0.0, max_y_m = 0.0;  // world extent shown

  // Image pixel coordinates (x right, y down; pixel centres at integers) of a
  // world point. North-up: world +y is image up.
  cv::Point2d ToPixel(const Eigen::Vector2d& p_world) const;
};
MapFigureLayout LayoutMapFigure(const MapFigureInput& input);

// Where each landmark's label goes, one per landmark in order: placed greedily
// (figure::PlaceLabels) inside the map, clear of the labels before it, of every
// landmark dot and true-object square and of the origin marker; `moved` ones
// get a thin leader line to their landmark.
std::vector<figure::PlacedLabel> PlaceLandmarkLabels(const MapFigureInput& input,
                                                     const MapFigureLayout& layout);

// The figure, CV_8UC3 BGR, of LayoutMapFigure(input).image_size. Draws only
// what the input holds (an all-empty input gives a blank map with title strip,
// axes and scale bar). The legend lists only what is drawn (and the origin and
// axes), and explains the labels: "L<id> <name>" and "L<id>". Colours: see
// figure_style.h (truth green, estimate red, smoothed magenta, dead reckoning
// dashed dark grey, landmarks teal, loop closures orange stars, start a black
// circle with a heading tick at the first pose of the truth path, else of the
// estimate, else of dead reckoning).
cv::Mat DrawMapFigure(const MapFigureInput& input);

}  // namespace salsa::harness
