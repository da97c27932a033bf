#include "harness/run_maps.h"

#include <cassert>

#include "harness/io/ros_map_writer.h"

namespace salsa::harness {

cv::Mat SampleOnTruthGeometry(const mapping::OccupancyGrid& grid, const sim::TruthGrid& truth) {
  cv::Mat out(truth.height, truth.width, CV_8U, cv::Scalar(kRosUnknown));
  for (int iy = 0; iy < truth.height; ++iy) {
    auto* row = out.ptr<std::uint8_t>(iy);
    for (int ix = 0; ix < truth.width; ++ix) {
      const Eigen::Vector2d centre(truth.origin_x_m + (ix + 0.5) * truth.cell_m,
                                   truth.origin_y_m + (iy + 0.5) * truth.cell_m);
      const mapping::CellIndex c = grid.WorldToCell(centre);
      if (!grid.Contains(c)) continue;
      switch (grid.Classify(c)) {
        case mapping::CellState::kOccupied:
          row[ix] = kRosOccupied;
          break;
        case mapping::CellState::kFree:
          row[ix] = kRosFree;
          break;
        case mapping::CellState::kUnknown:
          break;
      }
    }
  }
  return out;
}

mapping::OccupancyGrid RebuildGrid(const RunData& data, const mapping::GridOptions& options,
                                   const std::vector<geometry::Pose2>& track) {
  const sim::TruthGrid& g = data.truth_grid;
  const mapping::GridBounds bounds{g.origin_x_m, g.origin_y_m, g.origin_x_m + g.width * g.cell_m,
                                   g.origin_y_m + g.height * g.cell_m};
  std::vector<geometry::Pose2> poses;
  std::vector<mapping::ScanView> views;
  for (const StoredScan& s : data.scans) {
    assert(s.track_index < track.size());
    poses.push_back(track[s.track_index]);
    views.push_back({s.ranges_m,
                     data.scan_angle_min_rad,
                     data.scan_angle_increment_rad,
                     data.scan_max_range_m,
                     {}});
  }
  return mapping::OccupancyGrid::Build(options, bounds, poses, views);
}

}  // namespace salsa::harness
