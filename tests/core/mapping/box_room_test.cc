// Rebuilding the grid from the true trajectory in a synthetic room with analytic
// laser scans reproduces the true walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry/angles.h"
#include "core/mapping/occupancy_grid.h"

namespace salsa::mapping {
namespace {

using geometry::kPi;
using geometry::Pose2;

struct Segment {
  Eigen::Vector2d a, b;
};

// Two rooms in a 10 m x 10 m box: a wall at x = 5 from y = 0 to 6 (door above),
// and a 1 m x 1 m box at [7, 8] x [2, 3].
std::vector<Segment> Walls() {
  auto s = [](double ax, double ay, double bx, double by) { return Segment{{ax, ay}, {bx, by}}; };
  return {s(0, 0, 10, 0), s(10, 0, 10, 10), s(10, 10, 0, 10), s(0, 10, 0, 0), s(5, 0, 5, 6),
          s(7, 2, 8, 2),  s(8, 2, 8, 3),    s(8, 3, 7, 3),    s(7, 3, 7, 2)};
}

// Exact range along a ray to the nearest wall, NaN when beyond max range.
double CastRay(const Eigen::Vector2d& o, double angle, double max_range,
               const std::vector<Segment>& walls) {
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& w : walls) {
    const Eigen::Vector2d e = w.b - w.a;
    const double den = d.x() * (-e.y()) - d.y() * (-e.x());
    if (std::abs(den) < 1e-12) continue;
    const Eigen::Vector2d r = w.a - o;
    const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
    const double u = (d.x() * r.y() - d.y() * r.x()) / den;
    if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best < max_range ? best : std::numeric_limits<double>::quiet_NaN();
}

std::vector<Pose2> LoopTrajectory() {
  const std::vector<Eigen::Vector2d> way{{2, 2},   {2, 8}, {8.5, 8}, {8.5, 1.2},
                                         {6, 1.2}, {6, 7}, {2, 7},   {2, 2}};
  std::vector<Pose2> poses;
  for (size_t i = 0; i + 1 < way.size(); ++i) {
    const Eigen::Vector2d d = way[i + 1] - way[i];
    const double heading = std::atan2(d.y(), d.x());
    const int steps = static_cast<int>(std::ceil(d.norm() / 0.25));
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d p = way[i] + d * (static_cast<double>(k) / steps);
      poses.push_back({p.x(), p.y(), heading});
    }
  }
  return poses;
}

TEST(OccupancyGrid, RebuildFromTheTrueTrajectoryReproducesTheWalls) {
  const std::vector<Segment> walls = Walls();
  const std::vector<Pose2> poses = LoopTrajectory();
  constexpr int kBeams = 361;
  constexpr double kMaxRange = 8.0;
  const double increment = 2.0 * kPi / kBeams;  // full circle, no beam twice (as sim)
  std::vector<std::vector<double>> ranges(poses.size(), std::vector<double>(kBeams));
  std::vector<ScanView> scans(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    for (int b = 0; b < kBeams; ++b) {
      const double a = poses[i].theta_rad - kPi + b * increment;
      ranges[i][b] = CastRay(poses[i].translation(), a, kMaxRange, walls);
    }
    scans[i].ranges_m = ranges[i];
    scans[i].angle_min_rad = -kPi;
    scans[i].angle_increment_rad = increment;
    scans[i].max_range_m = kMaxRange;
  }
  const OccupancyGrid grid =
      OccupancyGrid::Build(GridOptions{}, GridBounds{0, 0, 10, 10}, poses, scans);

  // Truth: every cell a wall segment passes through.
  std::vector<char> truth(static_cast<size_t>(grid.width()) * grid.height(), 0);
  auto flat = [&](const CellIndex& c) { return static_cast<size_t>(c.iy) * grid.width() + c.ix; };
  for (const Segment& w : walls) {
    const int n = static_cast<int>((w.b - w.a).norm() / 0.005);
    for (int k = 0; k <= n; ++k) {
      const CellIndex c = grid.WorldToCell(w.a + (w.b - w.a) * (static_cast<double>(k) / n));
      if (grid.Contains(c)) truth[flat(c)] = 1;
    }
  }
  auto near = [&](const CellIndex& c, auto&& pred) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex n{c.ix + dx, c.iy + dy};
        if (grid.Contains(n) && pred(n)) return true;
      }
    return false;
  };
  int occupied = 0, occupied_near_truth = 0, truth_cells = 0, truth_found = 0;
  int interior = 0, interior_free = 0;
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      const CellIndex c{ix, iy};
      const bool occ = grid.Classify(c) == CellState::kOccupied;
      if (occ) {
        ++occupied;
        occupied_near_truth += near(c, [&](const CellIndex& n) { return truth[flat(n)] != 0; });
      }
      if (truth[flat(c)]) {
        ++truth_cells;
        truth_found +=
            near(c, [&](const CellIndex& n) { return grid.Classify(n) == CellState::kOccupied; });
      }
      // Open floor at least 0.3 m from any wall should be free.
      const Eigen::Vector2d p = grid.CellCenter(c);
      const bool inside = p.x() > 0.3 && p.x() < 9.7 && p.y() > 0.3 && p.y() < 9.7;
      const bool off_wall = std::abs(p.x() - 5.0) > 0.3 || p.y() > 6.3;
      const bool off_box = p.x() < 6.7 || p.x() > 8.3 || p.y() < 1.7 || p.y() > 3.3;
      if (inside && off_wall && off_box) {
        ++interior;
        interior_free += grid.Classify(c) == CellState::kFree;
      }
    }
  }
  ASSERT_GT(occupied, 0);
  const double precision = static_cast<double>(occupied_near_truth) / occupied;
  const double recall = static_cast<double>(truth_found) / truth_cells;
  const double free_fraction = static_cast<double>(interior_free) / interior;
  EXPECT_GE(precision, 0.99) << "recall " << recall << " free " << free_fraction;
  EXPECT_GE(recall, 0.97);
  EXPECT_GE(free_fraction, 0.97);
}

}  // namespace
}  // namespace salsa::mapping
