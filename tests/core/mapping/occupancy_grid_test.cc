#include "core/mapping/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "core/geometry/angles.h"
#include "core/mapping/bresenham.h"

namespace salsa::mapping {
namespace {

using geometry::kPi;
using geometry::Pose2;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

GridOptions NoMargin() {
  GridOptions o;
  o.margin_m = 0.0;
  return o;
}

ScanView OneBeam(const std::vector<double>& ranges, double angle_rad = 0.0,
                 double max_range_m = 8.0) {
  ScanView s;
  s.ranges_m = ranges;
  s.angle_min_rad = angle_rad;
  s.angle_increment_rad = 0.0;
  s.max_range_m = max_range_m;
  return s;
}

TEST(GridOptions, DefaultsAreValid) {
  EXPECT_FALSE(GridOptions{}.Validate().has_value());
}

TEST(GridOptions, ValidateNamesTheBrokenField) {
  GridOptions o;
  o.cell_m = 0.0;
  ASSERT_TRUE(o.Validate().has_value());
  EXPECT_NE(o.Validate()->find("cell_m"), std::string::npos);
  o = {};
  o.log_odds_miss = 0.1;
  EXPECT_NE(o.Validate()->find("log_odds_miss"), std::string::npos);
  o = {};
  o.free_threshold = 0.7;
  EXPECT_NE(o.Validate()->find("free_threshold"), std::string::npos);
}

TEST(OccupancyGrid, ExtentIsTheBoundsGrownByTheMargin) {
  const OccupancyGrid grid(GridOptions{}, GridBounds{0.0, 0.0, 10.0, 10.0});
  EXPECT_EQ(grid.width(), 110);
  EXPECT_EQ(grid.height(), 110);
  EXPECT_DOUBLE_EQ(grid.origin_m().x(), -0.5);
  EXPECT_DOUBLE_EQ(grid.origin_m().y(), -0.5);
  EXPECT_DOUBLE_EQ(grid.cell_m(), 0.1);
  EXPECT_EQ(grid.Classify({0, 0}), CellState::kUnknown);
}

TEST(OccupancyGrid, WorldToCellAndCellCenterAgree) {
  const OccupancyGrid grid(GridOptions{}, GridBounds{-3.0, 1.0, 4.0, 6.0});
  for (const CellIndex c : {CellIndex{0, 0}, CellIndex{17, 42}, CellIndex{79, 59}}) {
    EXPECT_EQ(grid.WorldToCell(grid.CellCenter(c)), c);
  }
  EXPECT_EQ(grid.WorldToCell({-3.5, 0.5}), (CellIndex{0, 0}));
  EXPECT_FALSE(grid.Contains(grid.WorldToCell({-3.6, 0.5})));
}

TEST(OccupancyGrid, RayClearsCellsBeforeTheHitAndMarksTheHit) {
  const GridOptions o = NoMargin();
  OccupancyGrid grid(o, GridBounds{0.0, 0.0, 5.0, 5.0});
  const std::vector<double> ranges{2.0};
  grid.Integrate(Pose2{1.05, 1.05, 0.0}, OneBeam(ranges));  // hit at x = 3.05
  for (int ix = 10; ix < 30; ++ix) {
    EXPECT_NEAR(grid.LogOdds({ix, 10}), o.log_odds_miss, 1e-6) << ix;
  }
  EXPECT_NEAR(grid.LogOdds({30, 10}), o.log_odds_hit, 1e-6);
  EXPECT_EQ(grid.LogOdds({31, 10}), 0.0);
  EXPECT_EQ(grid.LogOdds({9, 10}), 0.0);
  EXPECT_EQ(grid.LogOdds({20, 11}), 0.0);
  EXPECT_EQ(grid.Classify({30, 10}), CellState::kOccupied);  // p(0.847) = 0.7 > 0.65
}

TEST(OccupancyGrid, NoReturnBeamClearsToMaxRangeAndMarksNothingOccupied) {
  const GridOptions o = NoMargin();
  for (const double r : {kNaN, std::numeric_limits<double>::infinity(), 3.0, 7.5}) {
    OccupancyGrid grid(o, GridBounds{0.0, 0.0, 5.0, 5.0});
    const std::vector<double> ranges{r};
    grid.Integrate(Pose2{0.55, 0.55, kPi / 2}, OneBeam(ranges, 0.0, /*max_range_m=*/3.0));
    // Straight up along ix = 5, from iy = 5 to the max-range cell iy = 35 (excluded).
    for (int iy = 5; iy < 35; ++iy) EXPECT_NEAR(grid.LogOdds({5, iy}), o.log_odds_miss, 1e-6);
    for (int iy = 0; iy < grid.height(); ++iy)
      for (int ix = 0; ix < grid.width(); ++ix) EXPECT_LE(grid.LogOdds({ix, iy}), 0.0);
  }
}

TEST(OccupancyGrid, NegativeRangeIsSkipped) {
  OccupancyGrid grid(NoMargin(), GridBounds{0.0, 0.0, 5.0, 5.0});
  const std::vector<double> ranges{-1.0};
  grid.Integrate(Pose2{1.05, 1.05, 0.0}, OneBeam(ranges));
  EXPECT_EQ(grid.LogOdds({10, 10}), 0.0);
  EXPECT_EQ(grid.LogOdds({11, 10}), 0.0);
}

TEST(OccupancyGrid, LogOddsAreClamped) {
  const GridOptions o = NoMargin();
  OccupancyGrid grid(o, GridBounds{0.0, 0.0, 5.0, 5.0});
  const std::vector<double> ranges{2.0};
  for (int i = 0; i < 100; ++i) grid.Integrate(Pose2{1.05, 1.05, 0.0}, OneBeam(ranges));
  EXPECT_NEAR(grid.LogOdds({30, 10}), o.log_odds_max, 1e-6);
  EXPECT_NEAR(grid.LogOdds({20, 10}), o.log_odds_min, 1e-6);
  grid.SetLogOdds({0, 0}, 100.0);
  EXPECT_NEAR(grid.LogOdds({0, 0}), o.log_odds_max, 1e-6);
}

TEST(OccupancyGrid, HitWinsOverACrossingBeamInTheSameScan) {
  const GridOptions o = NoMargin();
  OccupancyGrid grid(o, GridBounds{0.0, 0.0, 5.0, 5.0});
  // Beam 0 hits cell (30, 10); beam 1 runs through it to x = 4.05.
  const std::vector<double> ranges{2.0, 3.0};
  ScanView scan = OneBeam(ranges);
  grid.Integrate(Pose2{1.05, 1.05, 0.0}, scan);
  EXPECT_NEAR(grid.LogOdds({30, 10}), o.log_odds_hit, 1e-6);
  EXPECT_NEAR(grid.LogOdds({40, 10}), o.log_odds_hit, 1e-6);
  EXPECT_NEAR(grid.LogOdds({20, 10}), o.log_odds_miss, 1e-6);  // once, not twice

  GridOptions every = o;
  every.update_cell_once_per_scan = false;
  OccupancyGrid grid2(every, GridBounds{0.0, 0.0, 5.0, 5.0});
  grid2.Integrate(Pose2{1.05, 1.05, 0.0}, scan);
  EXPECT_NEAR(grid2.LogOdds({20, 10}), 2 * o.log_odds_miss, 1e-6);
  EXPECT_NEAR(grid2.LogOdds({30, 10}), o.log_odds_hit + o.log_odds_miss, 1e-6);
}

TEST(OccupancyGrid, LaserMountingOffsetMovesAndTurnsTheBeam) {
  OccupancyGrid grid(NoMargin(), GridBounds{0.0, 0.0, 5.0, 5.0});
  const std::vector<double> ranges{1.0};
  ScanView scan = OneBeam(ranges);
  scan.T_robot_laser = Pose2{0.5, 0.0, kPi / 2};  // 0.5 m ahead, looking left
  grid.Integrate(Pose2{1.05, 1.05, 0.0}, scan);   // laser at (1.55, 1.05), beam along +y
  EXPECT_EQ(grid.Classify(grid.WorldToCell({1.55, 2.05})), CellState::kOccupied);
  EXPECT_LT(grid.LogOdds(grid.WorldToCell({1.55, 1.55})), 0.0);
  EXPECT_EQ(grid.LogOdds(grid.WorldToCell({1.05, 1.55})), 0.0);
}

TEST(OccupancyGrid, RaysFromOutsideTheGridOnlyTouchCellsInside) {
  OccupancyGrid grid(NoMargin(), GridBounds{0.0, 0.0, 2.0, 2.0});
  const std::vector<double> ranges{2.0};
  grid.Integrate(Pose2{-1.0, 1.05, 0.0}, OneBeam(ranges));  // enters at x = 0, hits x = 1.0
  EXPECT_LT(grid.LogOdds({0, 10}), 0.0);
  EXPECT_GT(grid.LogOdds({10, 10}), 0.0);
}

TEST(OccupancyGrid, ThresholdsMatchRosMapServer) {
  const GridOptions o;
  OccupancyGrid grid(o, GridBounds{0.0, 0.0, 1.0, 1.0});
  auto classify_p = [&](double p) {
    grid.SetLogOdds({0, 0}, ProbabilityToLogOdds(p));
    return grid.Classify({0, 0});
  };
  EXPECT_EQ(classify_p(0.66), CellState::kOccupied);
  EXPECT_EQ(classify_p(0.64), CellState::kUnknown);
  EXPECT_EQ(classify_p(0.5), CellState::kUnknown);
  EXPECT_EQ(classify_p(0.2), CellState::kUnknown);
  EXPECT_EQ(classify_p(0.19), CellState::kFree);

  // map_server reads a trinary PGM back as p = (255 - v) / 255 with the same
  // thresholds: our three pixel values must land in the same three classes.
  auto ros_class = [&](std::uint8_t v) {
    const double p = (255.0 - v) / 255.0;
    if (p > o.occupied_threshold) return CellState::kOccupied;
    if (p < o.free_threshold) return CellState::kFree;
    return CellState::kUnknown;
  };
  EXPECT_EQ(ros_class(kPgmFree), CellState::kFree);
  EXPECT_EQ(ros_class(kPgmOccupied), CellState::kOccupied);
  EXPECT_EQ(ros_class(kPgmUnknown), CellState::kUnknown);
}

TEST(OccupancyGrid, ImageRowZeroIsTheTopOfTheMap) {
  OccupancyGrid grid(NoMargin(), GridBounds{0.0, 0.0, 1.0, 2.0});  // 10 x 20 cells
  grid.SetLogOdds({0, 19}, 3.0);                                   // top-left in the world
  grid.SetLogOdds({9, 0}, -3.0);                                   // bottom-right
  const OccupancyImage image = grid.ToImage();
  ASSERT_EQ(image.width, 10);
  ASSERT_EQ(image.height, 20);
  ASSERT_EQ(image.pixels.size(), 200u);
  EXPECT_EQ(image.at(0, 0), kPgmOccupied);
  EXPECT_EQ(image.at(19, 9), kPgmFree);
  EXPECT_EQ(image.at(10, 5), kPgmUnknown);
}

TEST(Bresenham, VisitsAConnectedLineWithoutTheEndCell) {
  std::vector<std::pair<int, int>> cells;
  TraceLineExclusive(0, 0, 5, -2, [&](int x, int y) { cells.emplace_back(x, y); });
  ASSERT_EQ(cells.size(), 5u);  // max(|dx|, |dy|) cells, the end excluded
  EXPECT_EQ(cells.front(), std::make_pair(0, 0));
  for (size_t i = 1; i < cells.size(); ++i) {
    EXPECT_LE(std::abs(cells[i].first - cells[i - 1].first), 1);
    EXPECT_LE(std::abs(cells[i].second - cells[i - 1].second), 1);
  }
  EXPECT_LE(std::abs(cells.back().first - 5) + std::abs(cells.back().second + 2), 2);
  cells.clear();
  TraceLineExclusive(3, 3, 3, 3, [&](int x, int y) { cells.emplace_back(x, y); });
  EXPECT_TRUE(cells.empty());
}

}  // namespace
}  // namespace salsa::mapping
