// A detector stage picture a person can read: a caption strip on top (what the
// map is, with the paper's figure number), the picture itself unchanged, and a
// colour bar at the bottom saying what its grey levels (or colours) mean.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harness/io/colour_bar.h"

namespace salsa::harness {

struct StageCaption {
  std::string title;  // e.g. "Fig. 5  uniformity of the feature candidates, hue (Eq. 1)"
  std::vector<std::string> lines;  // what a value means, the options it used
  ColourScale scale;               // the picture's values
  std::string scale_caption;       // the bar's caption, e.g. "uniformity"
};

// CV_8UC3: CaptionStrip (CaptionStripHeight(lines) rows) above `picture`
// (CV_8UC1 or CV_8UC3, copied unchanged at column 0, converted to BGR), then the
// colour bar. As wide as the widest of the three (white padding), so at least
// picture.cols wide and CaptionStripHeight + kBarStripPx rows taller.
cv::Mat StageFigure(const cv::Mat& picture, const StageCaption& caption);

}  // namespace salsa::harness
