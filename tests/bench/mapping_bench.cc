// Occupancy-grid integration of one 361-beam scan (8 m max range, 0.1 m cells,
// 10 m x 10 m world).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry/angles.h"
#include "core/mapping/occupancy_grid.h"

namespace {

using salsa::geometry::kPi;
using salsa::geometry::Pose2;
using namespace salsa::mapping;

constexpr int kBeams = 361;
constexpr double kMaxRange = 8.0;

// Ranges from (x, y) to the walls of the [0, 10] x [0, 10] box; NaN past max range.
std::vector<double> BoxScan(double x, double y, double no_return_fraction) {
  std::vector<double> r(kBeams);
  for (int b = 0; b < kBeams; ++b) {
    const double a = -kPi + b * (2.0 * kPi / kBeams);
    const double c = std::cos(a), s = std::sin(a);
    double t = std::numeric_limits<double>::infinity();
    if (c > 1e-12) t = std::min(t, (10.0 - x) / c);
    if (c < -1e-12) t = std::min(t, -x / c);
    if (s > 1e-12) t = std::min(t, (10.0 - y) / s);
    if (s < -1e-12) t = std::min(t, -y / s);
    r[b] = t < kMaxRange ? t : std::numeric_limits<double>::quiet_NaN();
    if (b < no_return_fraction * kBeams) r[b] = std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

void Run(benchmark::State& state, bool once_per_scan, double no_return_fraction) {
  GridOptions options;
  options.update_cell_once_per_scan = once_per_scan;
  OccupancyGrid grid(options, GridBounds{0.0, 0.0, 10.0, 10.0});
  const std::vector<double> ranges = BoxScan(3.0, 4.0, no_return_fraction);
  ScanView scan;
  scan.ranges_m = ranges;
  scan.angle_min_rad = -kPi;
  scan.angle_increment_rad = 2.0 * kPi / kBeams;
  scan.max_range_m = kMaxRange;
  for (auto _ : state) {
    grid.Integrate(Pose2{3.0, 4.0, 0.3}, scan);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kBeams);
}

void BM_IntegrateScan_BoxRoom(benchmark::State& s) {
  Run(s, true, 0.0);
}
void BM_IntegrateScan_BoxRoom_EveryCrossing(benchmark::State& s) {
  Run(s, false, 0.0);
}
void BM_IntegrateScan_AllNoReturn(benchmark::State& s) {
  Run(s, true, 1.0);
}
BENCHMARK(BM_IntegrateScan_BoxRoom);
BENCHMARK(BM_IntegrateScan_BoxRoom_EveryCrossing);
BENCHMARK(BM_IntegrateScan_AllNoReturn);

}  // namespace

BENCHMARK_MAIN();
