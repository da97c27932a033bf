// Colour scales for the pictures salsa writes (detector stage maps, depth
// preview): how a value maps to a colour, and the bar that says so, with tick
// labels in the value's unit. Deterministic, LINE_AA, Hershey fonts
// (FONT_HERSHEY_SIMPLEX). Here and not in harness/figures because the detector
// outputs (harness/io) draw with it.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace salsa::harness {

struct ColourScale {
  double lo = 0.0, hi = 1.0;  // the values at the bar's two ends, lo < hi
  std::string unit;           // appended to the caption, e.g. "m", "deg"; may be empty
  int colormap = -1;          // cv::COLORMAP_* applied to (v - lo) / (hi - lo) · 255; -1: grey
  std::vector<double> ticks;  // the values labelled; empty: lo, the middle and hi
  bool hue_band = false;  // a band of the hues themselves (value = hue in degrees) under the bar
};

// The BGR colour of `value` on the scale (clamped to [lo, hi]).
cv::Vec3b ScaleColour(const ColourScale& scale, double value);

// A tick label: an integer when every tick is one, else two decimals.
std::string ScaleTickLabel(const ColourScale& scale, double value);

// A white strip `width` wide: "caption (unit)" at the left, then the bar from lo
// (left) to hi (right) with tick marks and labels under it. Height kBarStripPx
// (plus kHueBandPx with hue_band).
inline constexpr int kBarStripPx = 52;
inline constexpr int kMinBarStripWidthPx = 200;  // a narrower `width` is widened to this
inline constexpr int kHueBandPx = 8;
cv::Mat HorizontalColourBar(const ColourScale& scale, int width, const std::string& caption);

// A white panel `height` tall: the caption lines at the top, then the bar from hi
// (top) to lo (bottom) with tick labels right of it. kVerticalBarPanelPx wide.
inline constexpr int kVerticalBarPanelPx = 120;
cv::Mat VerticalColourBar(const ColourScale& scale, int height,
                          const std::vector<std::string>& caption);

}  // namespace salsa::harness
