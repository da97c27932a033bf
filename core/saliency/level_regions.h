// Connected regions of equal level (the "clusters" of paper §3.1, Fig. 11a),
// found on runs: each row is split into runs of equal level, and runs that touch a
// run of the same level in the row above (4-connectivity) are merged (union-find).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace salsa::saliency {

inline constexpr uchar kExcludedLevel = 255;  // a level that forms no region

struct LevelRun {
  int row = 0, begin = 0, end = 0;  // pixels [begin, end) of row
  int region = -1;                  // index into LevelRegions' per-region arrays
};

struct LevelRegions {
  std::vector<LevelRun> runs;         // row-major; excluded pixels are in no run
  std::vector<int> area_px;           // per region: pixel count
  std::vector<cv::Point2d> centroid;  // per region: mean pixel position (x = column, y = row)
};

// Regions of levels (CV_8U); pixels equal to kExcludedLevel belong to none. O(pixels).
LevelRegions LabelLevelRegions(const cv::Mat& levels);

// The same on a channel quantised on the fly: the level of a pixel is
// level_of_value[channel(u,v)], or kExcludedLevel where valid (if not empty) is 0.
// channel: CV_8U or CV_16U with values < level_of_value.size(). Saves the levels image.
LevelRegions LabelLevelRegions(const cv::Mat& channel, const std::vector<uchar>& level_of_value,
                               const cv::Mat& valid);

// CV_32S image of region indices, -1 on excluded pixels (for tests and figures).
cv::Mat RegionLabelImage(const LevelRegions& regions, cv::Size size);

// CV_32F image: value[region] on each region's pixels, 0 on excluded pixels.
cv::Mat PaintRegions(const LevelRegions& regions, const std::vector<float>& value, cv::Size size);

}  // namespace salsa::saliency
