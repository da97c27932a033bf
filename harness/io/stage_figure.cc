#include "harness/io/stage_figure.h"

#include <algorithm>

#include "harness/io/caption_strip.h"

namespace salsa::harness {

namespace {
constexpr int kMaxBarWidthPx = 520;  // a wider picture gets a bar this long
}  // namespace

cv::Mat StageFigure(const cv::Mat& picture, const StageCaption& c) {
  const int width = std::max(picture.cols, CaptionStripWidth(c.title, c.lines));
  const cv::Mat strip = CaptionStrip(c.title, c.lines, width);
  const cv::Mat bar = HorizontalColourBar(
      c.scale, std::min(std::max(picture.cols, 1), kMaxBarWidthPx), c.scale_caption);
  return StackVertically({strip, picture, bar});
}

}  // namespace salsa::harness
