// The maps of a run on the truth grid's geometry: the online grid, the grid
// rebuilt along the smoothed trajectory, the dead-reckoning grid, and the truth.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/occupancy_grid.h"
#include "harness/run_data.h"
#include "sim/truth_grid.h"

namespace salsa::harness {

// A grid sampled on the truth grid's cells (cell centres), as a CV_8U image in
// map_server values (occupied 0, free 254, unknown 205), grid layout (row 0 the
// lowest y) — the layout io/ros_map_writer.h and metrics/map_metrics.h take.
cv::Mat SampleOnTruthGeometry(const mapping::OccupancyGrid& grid, const sim::TruthGrid& truth);

// Rebuilds a grid from the stored scans at the poses of `track` (one per tick).
mapping::OccupancyGrid RebuildGrid(const RunData& data, const mapping::GridOptions& options,
                                   const std::vector<geometry::Pose2>& track);

}  // namespace salsa::harness
