// Pictures of the simulator's ground truth: colour-coded object-id masks, depth
// in millimetres and its viewable preview, the truth grid as a ROS map_server
// image, a scan over the grid.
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

// depth_preview.png: depth_m (CV_32F metres) colour-mapped (TURBO, 0–10 m, black
// where there is no depth) with a colour bar labelled in metres, CV_8UC3; see
// io/depth_preview.h for the layout. depth.png stays DepthMillimetres.
cv::Mat DepthPreview(const cv::Mat& depth_m);

// The truth grid as a CV_8U image in map_server values (occupied 0, free 254),
// laid out as the grid (row 0 is the lowest y; io/ros_map_writer.h flips it).
cv::Mat TruthGridImage(const sim::TruthGrid& grid);

// scan.png: the truth grid scaled by `px_per_cell`, north up, with the robot and
// the scan's returns (red: noisy; green: exact) drawn over it, axes in metres
// with the world origin marked, a legend and a title (figures/scan_figure.h).
cv::Mat DrawScanOverGrid(const sim::TruthGrid& grid, const sim::LaserScan& scan,
                         int px_per_cell = 4);

}  // namespace salsa::harness
