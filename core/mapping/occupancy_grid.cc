#include "core/mapping/occupancy_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/mapping/bresenham.h"

namespace salsa::mapping {

double LogOddsToProbability(double log_odds) {
  return 1.0 - 1.0 / (1.0 + std::exp(log_odds));
}

double ProbabilityToLogOdds(double p) {
  return std::log(p / (1.0 - p));
}

OccupancyGrid::OccupancyGrid(const GridOptions& options, const GridBounds& bounds)
    : options_(options) {
  assert(!options.Validate());
  assert(bounds.max_x_m > bounds.min_x_m && bounds.max_y_m > bounds.min_y_m);
  origin_m_ = {bounds.min_x_m - options.margin_m, bounds.min_y_m - options.margin_m};
  const double span_x = bounds.max_x_m - bounds.min_x_m + 2.0 * options.margin_m;
  const double span_y = bounds.max_y_m - bounds.min_y_m + 2.0 * options.margin_m;
  // The 1e-9 keeps an exact multiple of the cell from growing an extra column.
  width_ = std::max(1, static_cast<int>(std::ceil(span_x / options.cell_m - 1e-9)));
  height_ = std::max(1, static_cast<int>(std::ceil(span_y / options.cell_m - 1e-9)));
  cells_.assign(static_cast<size_t>(width_) * height_, 0.0f);
  stamp_.assign(cells_.size(), 0);
}

OccupancyGrid OccupancyGrid::Build(const GridOptions& options, const GridBounds& bounds,
                                   std::span<const geometry::Pose2> poses,
                                   std::span<const ScanView> scans) {
  assert(poses.size() == scans.size());
  OccupancyGrid grid(options, bounds);
  for (size_t i = 0; i < poses.size(); ++i) grid.Integrate(poses[i], scans[i]);
  return grid;
}

void OccupancyGrid::Clear() {
  std::fill(cells_.begin(), cells_.end(), 0.0f);
  std::fill(stamp_.begin(), stamp_.end(), 0u);
  scan_id_ = 0;
}

CellIndex OccupancyGrid::WorldToCell(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_m_.x()) / options_.cell_m)),
          static_cast<int>(std::floor((p.y() - origin_m_.y()) / options_.cell_m))};
}

Eigen::Vector2d OccupancyGrid::CellCenter(const CellIndex& c) const {
  return origin_m_ + options_.cell_m * Eigen::Vector2d(c.ix + 0.5, c.iy + 0.5);
}

size_t OccupancyGrid::Flat(const CellIndex& c) const {
  assert(Contains(c));
  return static_cast<size_t>(c.iy) * width_ + c.ix;
}

double OccupancyGrid::Probability(const CellIndex& c) const {
  return LogOddsToProbability(LogOdds(c));
}

CellState OccupancyGrid::Classify(const CellIndex& c) const {
  const double p = Probability(c);
  if (p > options_.occupied_threshold) return CellState::kOccupied;
  if (p < options_.free_threshold) return CellState::kFree;
  return CellState::kUnknown;
}

void OccupancyGrid::SetLogOdds(const CellIndex& c, double log_odds) {
  cells_[Flat(c)] =
      static_cast<float>(std::clamp(log_odds, options_.log_odds_min, options_.log_odds_max));
}

void OccupancyGrid::Update(size_t flat, double delta) {
  if (options_.update_cell_once_per_scan) {
    if (stamp_[flat] == scan_id_) return;
    stamp_[flat] = scan_id_;
  }
  const double v = cells_[flat] + delta;
  cells_[flat] = static_cast<float>(std::clamp(v, options_.log_odds_min, options_.log_odds_max));
}

void OccupancyGrid::Integrate(const geometry::Pose2& T_world_robot, const ScanView& scan) {
  if (++scan_id_ == 0) {  // wrapped: old stamps could collide with new ids
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    scan_id_ = 1;
  }
  const geometry::Pose2 T_world_laser = T_world_robot.Compose(scan.T_robot_laser);
  const Eigen::Vector2d origin = T_world_laser.translation();
  const CellIndex start = WorldToCell(origin);

  struct Beam {
    CellIndex end;
    bool hit;
  };
  auto beam_at = [&](size_t i, Beam* beam) {
    const double r = scan.ranges_m[i];
    if (r < 0.0) return false;  // invalid (NaN compares false and is a no-return)
    const bool hit = std::isfinite(r) && r < scan.max_range_m;
    if (!hit && !options_.clear_on_no_return) return false;
    const double range = hit ? r : scan.max_range_m;
    const double a = T_world_laser.theta_rad + scan.angle_min_rad +
                     static_cast<double>(i) * scan.angle_increment_rad;
    beam->end = WorldToCell(origin + range * Eigen::Vector2d(std::cos(a), std::sin(a)));
    beam->hit = hit;
    return true;
  };
  auto clear_ray = [&](const CellIndex& end) {
    TraceLineExclusive(start.ix, start.iy, end.ix, end.iy, [&](int x, int y) {
      const CellIndex c{x, y};
      if (Contains(c)) Update(Flat(c), options_.log_odds_miss);
    });
  };

  const size_t n = scan.ranges_m.size();
  Beam beam;
  if (options_.update_cell_once_per_scan) {
    // Hits first, so that a cell hit by one beam and crossed by another counts as hit.
    for (size_t i = 0; i < n; ++i) {
      if (beam_at(i, &beam) && beam.hit && Contains(beam.end))
        Update(Flat(beam.end), options_.log_odds_hit);
    }
    for (size_t i = 0; i < n; ++i) {
      if (beam_at(i, &beam)) clear_ray(beam.end);
    }
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!beam_at(i, &beam)) continue;
    clear_ray(beam.end);
    if (beam.hit && Contains(beam.end)) Update(Flat(beam.end), options_.log_odds_hit);
  }
}

OccupancyImage OccupancyGrid::ToImage() const {
  OccupancyImage image;
  image.width = width_;
  image.height = height_;
  image.pixels.resize(cells_.size());
  for (int iy = 0; iy < height_; ++iy) {
    const int row = height_ - 1 - iy;
    for (int ix = 0; ix < width_; ++ix) {
      std::uint8_t v = kPgmUnknown;
      switch (Classify({ix, iy})) {
        case CellState::kFree:
          v = kPgmFree;
          break;
        case CellState::kOccupied:
          v = kPgmOccupied;
          break;
        case CellState::kUnknown:
          break;
      }
      image.pixels[static_cast<size_t>(row) * width_ + ix] = v;
    }
  }
  return image;
}

}  // namespace salsa::mapping
