// OccupancyGrid: a log-odds occupancy grid built from planar laser scans.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/grid_bounds.h"
#include "core/mapping/grid_options.h"
#include "core/mapping/occupancy_image.h"
#include "core/mapping/scan_view.h"

namespace salsa::mapping {

enum class CellState { kUnknown, kFree, kOccupied };

// Cell (ix, iy) covers world [ox + ix·cell, ox + (ix+1)·cell) × [oy + iy·cell, …),
// where (ox, oy) = origin_m(), the lower-left corner of cell (0, 0).
struct CellIndex {
  int ix = 0;
  int iy = 0;
  bool operator==(const CellIndex&) const = default;
};

class OccupancyGrid {
 public:
  // Covers `bounds` grown by options.margin_m on every side; every cell starts
  // at log-odds 0 (p = 0.5, unknown). Asserts that the options are valid and
  // the bounds non-empty.
  OccupancyGrid(const GridOptions& options, const GridBounds& bounds);

  // Rebuilds a grid from scratch: integrates scans[i] at poses[i], in order.
  // Asserts that the two have the same size.
  static OccupancyGrid Build(const GridOptions& options, const GridBounds& bounds,
                             std::span<const geometry::Pose2> poses,
                             std::span<const ScanView> scans);

  // Integrates one scan taken at `T_world_robot`. For every beam: the cells from
  // the laser's cell up to (excluding) the end cell get log_odds_miss; a beam with
  // a return adds log_odds_hit to its end cell; a no-return beam (see ScanView)
  // only clears, out to max_range_m. Log-odds are clamped to [min, max]. Cells
  // outside the grid are skipped. With update_cell_once_per_scan, each cell
  // changes at most once per scan and a hit wins over a miss.
  void Integrate(const geometry::Pose2& T_world_robot, const ScanView& scan);

  // Sets every cell back to unknown.
  void Clear();

  int width() const { return width_; }
  int height() const { return height_; }
  double cell_m() const { return options_.cell_m; }
  Eigen::Vector2d origin_m() const { return origin_m_; }
  const GridOptions& options() const { return options_; }

  bool Contains(const CellIndex& c) const {
    return c.ix >= 0 && c.iy >= 0 && c.ix < width_ && c.iy < height_;
  }
  // The cell holding a world point (it may lie outside the grid; see Contains).
  CellIndex WorldToCell(const Eigen::Vector2d& p_world_m) const;
  // The cell's centre in the world frame.
  Eigen::Vector2d CellCenter(const CellIndex& c) const;

  // Accessors assert Contains(c).
  double LogOdds(const CellIndex& c) const { return cells_[Flat(c)]; }
  double Probability(const CellIndex& c) const;
  // ROS map_server rule: occupied if p > occupied_threshold, free if
  // p < free_threshold, else unknown.
  CellState Classify(const CellIndex& c) const;
  // Free 254, occupied 0, unknown 205 (see OccupancyImage).
  OccupancyImage ToImage() const;

  // Sets one cell's log-odds (clamped); for tests and for seeding a prior map.
  void SetLogOdds(const CellIndex& c, double log_odds);

 private:
  size_t Flat(const CellIndex& c) const;
  void Update(size_t flat, double delta);

  GridOptions options_;
  Eigen::Vector2d origin_m_;
  int width_ = 0;
  int height_ = 0;
  std::vector<float> cells_;          // log-odds, row-major by iy
  std::vector<std::uint32_t> stamp_;  // scan id of a cell's last update (once-per-scan)
  std::uint32_t scan_id_ = 0;
};

// Log-odds <-> probability.
double LogOddsToProbability(double log_odds);
double ProbabilityToLogOdds(double p);

}  // namespace salsa::mapping
