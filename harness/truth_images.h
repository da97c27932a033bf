// Pictures of the simulator's ground truth: colour-coded object-id masks, depth
// in millimetres, the truth grid as a ROS map_server image, a scan over the grid.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <vector>

#include "sim/frame.h"
#include "sim/truth_grid.h"

namespace salsa::harness {

// The colour (BGR) of an object id: a distinct hue per feature index, fixed
// greys/browns for wall, floor, other; black for none.
cv::Vec3b ObjectIdColour(int object_id);

// CV_8UC3 colour-coded mask of a CV_32S object-id image.
cv::Mat ColourMask(const cv::Mat& object_ids);

// {"colours": [{"id", "name", "bgr"}...]} for every id present in the mask.
nlohmann::ordered_json MaskLegend(const cv::Mat& object_ids,
                                  const std::vector<sim::FeatureObject>& features);

// CV_16U depth in millimetres (rounded, saturated at 65535); 0 where there is no
// depth (inf / NaN).
cv::Mat DepthMillimetres(const cv::Mat& depth_m);

// The truth grid as a CV_8U image in map_server values (occupied 0, free 254),
// laid out as the grid (row 0 is the lowest y; io/ros_map_writer.h flips it).
cv::Mat TruthGridImage(const sim::TruthGrid& grid);

// The truth grid scaled by `px_per_cell`, north up, with the robot and the
// scan's returns (red: noisy; green: exact) drawn over it.
cv::Mat DrawScanOverGrid(const sim::TruthGrid& grid, const sim::LaserScan& scan,
                         int px_per_cell = 4);

}  // namespace salsa::harness
