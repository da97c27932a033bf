// OccupancyImage: an 8-bit occupancy picture in the ROS map_server PGM convention.
#pragma once

#include <cstdint>
#include <vector>

namespace salsa::mapping {

// Pixel values as map_server's map_saver writes them (trinary mode).
inline constexpr std::uint8_t kPgmFree = 254;
inline constexpr std::uint8_t kPgmOccupied = 0;
inline constexpr std::uint8_t kPgmUnknown = 205;

// Row-major, `height` rows of `width` pixels; row 0 is the top of the image,
// i.e. the grid's highest y row, so the image's lower-left pixel is the grid
// origin (as map_server's `origin` expects). Wrap it without a copy as
// cv::Mat(height, width, CV_8UC1, pixels.data()).
struct OccupancyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  std::uint8_t at(int row, int col) const { return pixels[static_cast<size_t>(row) * width + col]; }
};

}  // namespace salsa::mapping
