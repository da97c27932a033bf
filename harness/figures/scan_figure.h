// The render's scan.png: one laser scan over the true occupancy grid, north up,
// with metric axes (x, y in metres, the world origin marked) and a legend
// naming every mark: true walls (occupied cells of the simulator's grid), free
// cells, the noisy returns (red), the exact returns (green), the robot.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "harness/figures/axes.h"

namespace salsa::harness {

inline const cv::Scalar kScanNoisy{0, 0, 255};   // noisy returns (red)
inline const cv::Scalar kScanExact{0, 160, 0};   // exact returns (green)
inline const cv::Scalar kScanRobot{255, 80, 0};  // the robot (blue)

struct ScanFigureInput {
  // CV_8U in the map_server convention (occupied 0, free 254), grid layout:
  // row 0 is the lowest y; cell (r, c) covers [origin_x_m + c·cell_m, +cell_m) ×
  // [origin_y_m + r·cell_m, +cell_m). May be empty.
  cv::Mat grid;
  double cell_m = 0.1;
  double origin_x_m = 0.0, origin_y_m = 0.0;
  geometry::Pose2 robot;                         // world frame
  std::vector<Eigen::Vector2d> noisy_returns_m;  // world (x, y) of each noisy return
  std::vector<Eigen::Vector2d> exact_returns_m;  // world (x, y) of each exact return
  std::string title;
  double px_per_m = 40.0;  // > 0
};

// The map shows the grid's extent (with no grid: 1 m around the robot) at
// px_per_m, kAxisLeftPx right of the left edge and below a title strip, with
// kAxisBottomPx below it for the x axis; the legend panel sits to its right.
struct ScanFigureLayout {
  cv::Size image_size;
  figure::MapFrame frame;  // where the map lies
};
ScanFigureLayout LayoutScanFigure(const ScanFigureInput& input);

// CV_8UC3 BGR of LayoutScanFigure(input).image_size.
cv::Mat DrawScanFigure(const ScanFigureInput& input);

}  // namespace salsa::harness
