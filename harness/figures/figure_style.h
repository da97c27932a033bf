// Figure style shared by the run's figures: the palette (so a series has the
// same colour in every figure), dashed lines, "nice" axis ticks and legends.
// Everything draws antialiased (LINE_AA) with Hershey fonts and is
// deterministic: the same input gives the same pixels.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace salsa::harness::figure {

// BGR colours.
inline const cv::Scalar kWhite{255, 255, 255};
inline const cv::Scalar kBlack{0, 0, 0};
inline const cv::Scalar kText{30, 30, 30};
inline const cv::Scalar kGridLine{205, 205, 205};    // plot grid, visible over the 2σ band too
inline const cv::Scalar kTruth{0, 160, 0};           // truth path (green)
inline const cv::Scalar kEstimate{0, 0, 220};        // SLAM estimate (red)
inline const cv::Scalar kSmoothed{200, 0, 200};      // smoothed path (magenta)
inline const cv::Scalar kDeadReckoning{80, 80, 80};  // odometry only (dark grey, dashed)
inline const cv::Scalar kTruthWall{230, 120, 20};    // truth walls (blue, blended)
inline const cv::Scalar kLandmark{150, 110, 0};      // landmark dots and 2σ ellipses (teal)
inline const cv::Scalar kTruthObject{0, 100, 0};     // true object squares (dark green)
inline const cv::Scalar kLoopClosure{0, 140, 255};   // loop-closure stars (orange)
inline const cv::Scalar kSigmaBand{215, 215, 255};   // 2σ band fill (light red)
inline const cv::Scalar kMatchLine{0, 255, 0};       // keypoint match lines (bright green)
inline const cv::Scalar kKeypoint{0, 220, 255};      // keypoint circles (yellow)

inline constexpr int kFont = 0;  // cv::FONT_HERSHEY_SIMPLEX
inline constexpr int kDashOnPx = 8;
inline constexpr int kDashOffPx = 5;

// Points carry 4 fractional bits when handed to OpenCV (shift = kShift), so
// sub-pixel positions are not rounded away.
inline constexpr int kShift = 4;
cv::Point Fixed(const cv::Point2d& p);

// A polyline; `dashed` draws kDashOnPx on, kDashOffPx off along its length.
// Non-finite points break the line.
void DrawPolyline(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar& colour,
                  int thickness, bool dashed);

// Axis ticks in [lo, hi] with a step of 1, 2 or 5 × 10^k giving about
// `target_count` intervals. lo < hi, both finite (asserted).
struct Ticks {
  double step = 1.0;
  std::vector<double> values;  // multiples of step inside [lo, hi], ascending
};
Ticks NiceTicks(double lo, double hi, int target_count = 5);

// [lo, hi] widened outwards to whole multiples of NiceTicks(lo, hi).step, with
// every tick of that step from the new lo to the new hi. lo < hi, both finite.
struct TickRange {
  double lo = 0.0, hi = 1.0;
  Ticks ticks;
};
TickRange WholeTicks(double lo, double hi);

// A tick label with as many decimals as the step needs ("0.25", "10", "-2").
std::string FormatTick(double value, double step);

// One legend entry: a swatch then the label. A label with '\n' takes one row
// per line, the lines after the first indented under the first (no swatch).
// kNone: no swatch, the text starts where the swatch would be (a note).
// kPoint: a small filled dot (one point of a point cloud).
// kText: the swatch is `sample` drawn in `colour` with a white halo (e.g. "L7").
struct LegendEntry {
  enum class Swatch {
    kLine,
    kDashedLine,
    kThickLine,
    kDot,
    kBand,
    kSquare,
    kStar,
    kCircle,
    kPatch,
    kNone,
    kText,
    kPoint
  };
  LegendEntry() = default;
  LegendEntry(Swatch swatch_, cv::Scalar colour_, std::string label_, std::string sample_ = {})
      : swatch(swatch_), colour(colour_), label(std::move(label_)), sample(std::move(sample_)) {}
  Swatch swatch = Swatch::kLine;
  cv::Scalar colour = kBlack;
  std::string label;
  std::string sample;  // kText only
};

// Height in pixels of a vertical legend of `entries` one-line entries.
int LegendHeight(int entries);
// Height in pixels of the vertical legend of `entries` (multi-line labels count each line).
int LegendHeight(const std::vector<LegendEntry>& entries);
// Width in pixels the legend of `entries` needs to fit its longest line.
int LegendWidth(const std::vector<LegendEntry>& entries);
// Draws a framed vertical legend with its top-left corner at `origin`, `width` wide.
void DrawLegend(cv::Mat& img, cv::Point origin, int width, const std::vector<LegendEntry>& entries);
// Draws a single swatch centred on `centre`, about 24 px wide (kText: its
// sample, left-aligned at the swatch's left edge, may be wider).
void DrawSwatch(cv::Mat& img, cv::Point centre, const LegendEntry& entry);

// Text in kText with the given scale; `origin` is the baseline's left end.
void PutText(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
             int thickness = 1);
// The same with a white halo, legible over walls and lines.
void PutHaloText(cv::Mat& img, const std::string& text, cv::Point origin, double scale);

}  // namespace salsa::harness::figure
