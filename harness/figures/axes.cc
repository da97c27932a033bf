#include "harness/figures/axes.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace salsa::harness::figure {
namespace {

constexpr int kPxPerTick = 60;       // about one tick per this many pixels
constexpr int kTickPx = 5;           // tick mark length, outside the map
constexpr double kTickScale = 0.45;  // tick label font scale
constexpr double kGridAlpha = 0.3;   // weight of the grid-line colour over the map
const cv::Scalar kGridInk{120, 120, 120};
constexpr int kOriginArmPx = 9;

Ticks TicksOver(double lo, double hi, int length_px) {
  if (!(hi > lo)) return {};
  return NiceTicks(lo, hi, std::max(2, length_px / kPxPerTick));
}

int Round(double v) {
  return static_cast<int>(std::lround(v));
}

void BlendPixel(cv::Mat& img, int r, int c) {
  cv::Vec3b& px = img.at<cv::Vec3b>(r, c);
  for (int k = 0; k < 3; ++k)
    px[k] = cv::saturate_cast<uchar>(kGridAlpha * kGridInk[k] + (1 - kGridAlpha) * px[k]);
}

cv::Size TextSize(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline);
}

// Dark text turned a quarter counter-clockwise, its top-left corner at `at`
// (reading bottom to top, like a y axis title).
void PutVerticalText(cv::Mat& img, const std::string& text, cv::Point at, double scale) {
  const cv::Size s = TextSize(text, scale);
  cv::Mat strip(s.height + 8, s.width + 4, CV_8UC3, kWhite);
  PutText(strip, text, {2, s.height + 2}, scale);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect dst = cv::Rect(at, turned.size()) & cv::Rect(0, 0, img.cols, img.rows);
  if (dst.empty()) return;
  cv::Mat target = img(dst);
  cv::min(target, turned(cv::Rect(dst.tl() - at, dst.size())), target);
}

}  // namespace

cv::Point2d MapFrame::ToPixel(const Eigen::Vector2d& p) const {
  return {rect.x + (p.x() - min_x_m) * px_per_m - 0.5, rect.y + (max_y_m - p.y()) * px_per_m - 0.5};
}

Ticks XTicks(const MapFrame& f) {
  return TicksOver(f.min_x_m, f.MaxXM(), f.rect.width);
}
Ticks YTicks(const MapFrame& f) {
  return TicksOver(f.MinYM(), f.max_y_m, f.rect.height);
}

void DrawAxisGridLines(cv::Mat& img, const MapFrame& f) {
  const cv::Rect r = f.rect & cv::Rect(0, 0, img.cols, img.rows);
  if (r.empty()) return;
  cv::Mat on = cv::Mat::zeros(r.size(), CV_8U);  // each pixel blended once, crossings too
  for (double t : XTicks(f).values) {
    const int u = Round(f.ToPixel({t, 0.0}).x) - r.x;
    if (u >= 0 && u < r.width) on.col(u).setTo(1);
  }
  for (double t : YTicks(f).values) {
    const int v = Round(f.ToPixel({0.0, t}).y) - r.y;
    if (v >= 0 && v < r.height) on.row(v).setTo(1);
  }
  for (int v = 0; v < r.height; ++v)
    for (int u = 0; u < r.width; ++u)
      if (on.at<uchar>(v, u)) BlendPixel(img, r.y + v, r.x + u);
}

void DrawMapAxes(cv::Mat& img, const MapFrame& f) {
  const int bottom = f.rect.y + f.rect.height;  // first row below the map
  const int left = f.rect.x - 1;                // last column left of the map
  const Ticks xt = XTicks(f), yt = YTicks(f);
  int label_bottom = bottom + kTickPx;
  for (double t : xt.values) {
    const int u = Round(f.ToPixel({t, 0.0}).x);
    cv::line(img, {u, bottom}, {u, bottom + kTickPx}, kBlack, 1);
    const std::string label = FormatTick(t, xt.step);
    const cv::Size s = TextSize(label, kTickScale);
    PutText(img, label, {u - s.width / 2, bottom + kTickPx + 4 + s.height}, kTickScale);
    label_bottom = std::max(label_bottom, bottom + kTickPx + 4 + s.height);
  }
  int label_left = left - kTickPx;
  for (double t : yt.values) {
    const int v = Round(f.ToPixel({0.0, t}).y);
    cv::line(img, {left - kTickPx, v}, {left, v}, kBlack, 1);
    const std::string label = FormatTick(t, yt.step);
    const cv::Size s = TextSize(label, kTickScale);
    PutText(img, label, {left - kTickPx - 4 - s.width, v + s.height / 2}, kTickScale);
    label_left = std::min(label_left, left - kTickPx - 4 - s.width);
  }
  const std::string x_title = "x (m)";
  const cv::Size xs = TextSize(x_title, 0.5);
  PutText(img, x_title, {f.rect.x + f.rect.width / 2 - xs.width / 2, label_bottom + 8 + xs.height},
          0.5);
  const std::string y_title = "y (m)";
  const cv::Size ys = TextSize(y_title, 0.5);
  PutVerticalText(
      img, y_title,
      {std::max(0, label_left - ys.height - 14), f.rect.y + f.rect.height / 2 - ys.width / 2}, 0.5);
}

cv::Rect OriginMarkerBounds(const MapFrame& f) {
  if (!(0.0 >= f.min_x_m && 0.0 <= f.MaxXM() && 0.0 >= f.MinYM() && 0.0 <= f.max_y_m)) return {};
  const cv::Point2d c = f.ToPixel({0.0, 0.0});
  const cv::Size s = TextSize("0,0", kTickScale);
  const int x0 = Round(c.x) - kOriginArmPx - 2, y0 = Round(c.y) - kOriginArmPx - 6 - s.height;
  return {x0, y0, 2 * kOriginArmPx + 4 + s.width + 4, 2 * kOriginArmPx + 8 + s.height};
}

bool DrawOriginMarker(cv::Mat& img, const MapFrame& f) {
  if (OriginMarkerBounds(f).empty()) return false;
  const cv::Point2d c = f.ToPixel({0.0, 0.0});
  const cv::Point2d h(kOriginArmPx, 0), v(0, kOriginArmPx);
  for (const auto& [colour, thickness] : {std::pair{kWhite, 4}, std::pair{kOrigin, 2}}) {
    cv::line(img, Fixed(c - h), Fixed(c + h), colour, thickness, cv::LINE_AA, kShift);
    cv::line(img, Fixed(c - v), Fixed(c + v), colour, thickness, cv::LINE_AA, kShift);
  }
  cv::circle(img, Fixed(c), 5 << kShift, kOrigin, 1, cv::LINE_AA, kShift);
  PutHaloText(img, "0,0", {Round(c.x) + kOriginArmPx - 2, Round(c.y) - kOriginArmPx - 2},
              kTickScale);
  return true;
}

}  // namespace salsa::harness::figure
