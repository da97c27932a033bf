// Occupancy maps in the ROS map_server format: a binary PGM image and the YAML
// that describes it, loadable by `map_server` / `nav2_map_server` and RViz.
//
// Input convention: a CV_8U image whose pixel values already follow
// map_server's trinary convention — occupied 0, free 254, unknown 205 — laid
// out as the grid is: row r, column c is the cell whose lower-left corner is
// at (origin_x_m + c * resolution_m, origin_y_m + r * resolution_m), so row 0
// is the map's bottom (min y). PGM row 0 is the image's top, which map_server
// takes as max y, so the PGM holds the image flipped vertically. `origin` in
// the YAML is the world pose of the PGM's lower-left pixel, i.e. of cell
// (0, 0) — the same origin as the grid's.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace salsa::harness {

inline constexpr unsigned char kRosOccupied = 0;
inline constexpr unsigned char kRosFree = 254;
inline constexpr unsigned char kRosUnknown = 205;

struct RosMapGeometry {
  double resolution_m = 0.05;  // cell edge, metres per pixel, > 0
  double origin_x_m = 0.0;     // world x of cell (0, 0)'s lower-left corner
  double origin_y_m = 0.0;     // world y of cell (0, 0)'s lower-left corner
};

// The PGM bytes: "P5\n<W> <H>\n255\n" then the rows, top (max y) first.
std::string FormatRosPgm(const cv::Mat& image);

// The YAML text:
//   image: <image_file>
//   resolution: <%.9g>
//   origin: [<x %.9g>, <y %.9g>, 0.0]
//   negate: 0
//   occupied_thresh: 0.65
//   free_thresh: 0.196
//   mode: trinary
std::string FormatRosMapYaml(const std::string& image_file, const RosMapGeometry& geometry);

// Writes `<stem>.pgm` and `<stem>.yaml` beside each other for yaml_path
// `<dir>/<stem>.yaml` (the YAML names the PGM by file name only), both
// atomically. Throws std::runtime_error naming the file that failed.
void WriteRosMap(const std::filesystem::path& yaml_path, const cv::Mat& image,
                 const RosMapGeometry& geometry);

}  // namespace salsa::harness
