// Occupancy-map quality against the true map: occupied-cell precision and
// recall, and a measure of walls drawn twice (the mark of a map built from a
// drifting pose).
//
// Both maps are CV_8U masks of identical geometry (same size, origin and cell
// size; asserted): non-zero = occupied. OccupiedMask() makes one from a
// ROS-convention image.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace salsa::harness {

// Non-zero where a ROS map_server image (occupied 0, free 254, unknown 205) is
// occupied, i.e. where the pixel is 0.
cv::Mat OccupiedMask(const cv::Mat& ros_image);

// With tolerance r cells (Chebyshev distance, r = 1: the 8-neighbourhood),
//   precision = #{built cells with a truth cell within r} / #{built cells},
//   recall    = #{truth cells with a built cell within r} / #{truth cells}.
// Each is NaN when its denominator is 0.
struct OccupancyMetrics {
  double precision = 0.0;
  double recall = 0.0;
  int built_occupied_cells = 0;
  int truth_occupied_cells = 0;
};

OccupancyMetrics ComputeOccupancyMetrics(const cv::Mat& built_occupied,
                                         const cv::Mat& truth_occupied, int tolerance_cells = 1);

// Doubled walls. A truth cell c is a *wall cell* when the truth cells
// 8-connected to it inside the square window of radius
// normal_window_radius_cells around it are line-like: the eigenvalues
// l_min <= l_max of their position covariance have l_min <= max_eigen_ratio *
// l_max. Its unit normal n is the eigenvector of l_min. (Corners and blobs are
// not wall cells.) On each side s = +1, -1:
//   walk from c along s*n (cell at round(c + k*s*n), k = 1, 2, ...) while the
//   cell is truth-occupied; the last truth cell passed is the wall's surface
//   cell on that side, at step k_s. Cells at distance j = 1 .. max_offset_cells
//   beyond the surface (steps k_s + j) form the side's probe.
//   The side is *assessable* when the probe stays inside the map, no probe
//   cell is truth-occupied, and no probe cell at distance >= min_offset_cells
//   has a truth-occupied 8-neighbour (the probe does not run into, or along,
//   other real structure such as a perpendicular wall at a corner).
//   The side is *doubled* when a built occupied cell is at a probe distance j
//   in [min_offset_cells, max_offset_cells].
// Probe cells at distance < min_offset_cells (those adjacent to the truth
// wall) are ignored, occupied or not: a wall drawn slightly thick is not a
// doubled wall. Distances start at the wall's surface, so a thick truth wall
// does not count its own far face.
//   doubled_wall_frac = #{wall cells with a doubled side}
//                     / #{wall cells with at least one assessable side}.
// A copy of a wall shifted sideways by 2–6 cells (0.1–0.3 m at 0.05 m cells)
// lies on one side of the truth wall, so one doubled side is enough; the map
// with the wall drawn once scores ~0. NaN when no wall cell is assessable.
struct DoubledWallOptions {
  int min_offset_cells = 2;            // nearest probe distance that counts, cells, >= 1
  int max_offset_cells = 6;            // farthest probe distance, cells, >= min_offset_cells
  int normal_window_radius_cells = 5;  // neighbourhood for the wall direction, cells, >= 1
  double max_eigen_ratio = 0.35;       // l_min / l_max at most this for a wall cell, [0, 1]

  // nullopt when valid, else a message naming the field and its value.
  std::optional<std::string> Validate() const;
};

struct DoubledWallMetrics {
  double doubled_wall_frac = 0.0;  // the metric `*map_doubled_wall`
  int wall_cells_assessed = 0;     // the denominator
  int doubled_wall_cells = 0;      // the numerator
};

DoubledWallMetrics ComputeDoubledWall(const cv::Mat& built_occupied, const cv::Mat& truth_occupied,
                                      const DoubledWallOptions& options = {});

}  // namespace salsa::harness
