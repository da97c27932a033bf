#include "harness/figures/figure_style.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace salsa::harness::figure {
namespace {

bool Finite(const cv::Point2d& p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

void Segment(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& colour,
             int thickness) {
  cv::line(img, Fixed(a), Fixed(b), colour, thickness, cv::LINE_AA, kShift);
}

}  // namespace

cv::Point Fixed(const cv::Point2d& p) {
  // Clamped far outside any image so a wild value cannot overflow an int.
  constexpr double kScale = 1 << kShift, kLimit = 1 << 28;
  const auto fix = [&](double v) {
    return static_cast<int>(std::lround(std::clamp(v * kScale, -kLimit, kLimit)));
  };
  return {fix(p.x), fix(p.y)};
}

void DrawPolyline(cv::Mat& img, const std::vector<cv::Point2d>& points, const cv::Scalar& colour,
                  int thickness, bool dashed) {
  double phase = 0.0;  // distance into the current on+off period, px
  const double period = kDashOnPx + kDashOffPx;
  for (size_t i = 1; i < points.size(); ++i) {
    const cv::Point2d& a = points[i - 1];
    const cv::Point2d& b = points[i];
    if (!Finite(a) || !Finite(b)) {
      phase = 0.0;
      continue;
    }
    if (!dashed) {
      Segment(img, a, b, colour, thickness);
      continue;
    }
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double s = 0.0;  // distance along this segment, px
    while (s < length) {
      const bool on = phase < kDashOnPx;
      const double to_switch = on ? kDashOnPx - phase : period - phase;
      const double step = std::min(to_switch, length - s);
      if (on && step > 0.0) {
        const cv::Point2d p0 = a + (b - a) * (s / length);
        const cv::Point2d p1 = a + (b - a) * ((s + step) / length);
        Segment(img, p0, p1, colour, thickness);
      }
      s += step;
      phase = std::fmod(phase + step, period);
    }
  }
  if (points.size() == 1 && Finite(points[0])) {
    cv::circle(img, Fixed(points[0]), (thickness + 1) << (kShift - 1), colour, cv::FILLED,
               cv::LINE_AA, kShift);
  }
}

Ticks NiceTicks(double lo, double hi, int target_count) {
  assert(std::isfinite(lo) && std::isfinite(hi) && lo < hi && target_count > 0);
  const double raw = (hi - lo) / target_count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double unit = norm < 1.5 ? 1.0 : norm < 3.5 ? 2.0 : norm < 7.5 ? 5.0 : 10.0;
  Ticks ticks;
  ticks.step = unit * magnitude;
  const long first = static_cast<long>(std::ceil(lo / ticks.step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / ticks.step + 1e-9));
  for (long k = first; k <= last; ++k) ticks.values.push_back(k * ticks.step);
  return ticks;
}

TickRange WholeTicks(double lo, double hi) {
  const double step = NiceTicks(lo, hi).step;
  TickRange r;
  r.lo = std::floor(lo / step + 1e-9) * step;
  r.hi = std::ceil(hi / step - 1e-9) * step;
  r.ticks.step = step;
  for (long k = std::lround(r.lo / step); k <= std::lround(r.hi / step); ++k)
    r.ticks.values.push_back(k * step);
  return r;
}

std::string FormatTick(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::abs(value) < step * 1e-6) value = 0.0;  // never "-0"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

void PutText(cv::Mat& img, const std::string& text, cv::Point origin, double scale, int thickness) {
  cv::putText(img, text, origin, kFont, scale, kText, thickness, cv::LINE_AA);
}

void PutHaloText(cv::Mat& img, const std::string& text, cv::Point origin, double scale) {
  cv::putText(img, text, origin, kFont, scale, kWhite, 3, cv::LINE_AA);
  PutText(img, text, origin, scale);
}

namespace {
constexpr int kLegendRowPx = 20;
constexpr int kLegendPadPx = 8;
constexpr int kSwatchHalfPx = 12;
}  // namespace

int LegendHeight(int entries) {
  return entries * kLegendRowPx + 2 * kLegendPadPx;
}

namespace {

std::vector<std::string> Lines(const std::string& label) {
  std::vector<std::string> lines;
  size_t from = 0;
  for (size_t nl; (nl = label.find('\n', from)) != std::string::npos; from = nl + 1)
    lines.push_back(label.substr(from, nl - from));
  lines.push_back(label.substr(from));
  return lines;
}

int TextWidth(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline).width;
}

constexpr double kLegendScale = 0.45;

// Where an entry's text starts, right of its swatch (kText: of its sample).
int TextOffset(const LegendEntry& e) {
  if (e.swatch == LegendEntry::Swatch::kNone) return kLegendPadPx;
  const int swatch_w = e.swatch == LegendEntry::Swatch::kText
                           ? std::max(2 * kSwatchHalfPx, TextWidth(e.sample, kLegendScale))
                           : 2 * kSwatchHalfPx;
  return 2 * kLegendPadPx + swatch_w;
}

}  // namespace

int LegendHeight(const std::vector<LegendEntry>& entries) {
  int rows = 0;
  for (const auto& e : entries) rows += static_cast<int>(Lines(e.label).size());
  return LegendHeight(rows);
}

int LegendWidth(const std::vector<LegendEntry>& entries) {
  int w = 0;
  for (const auto& e : entries)
    for (const auto& line : Lines(e.label))
      w = std::max(w, TextOffset(e) + TextWidth(line, kLegendScale));
  return w + kLegendPadPx;
}

void DrawSwatch(cv::Mat& img, cv::Point c, const LegendEntry& e) {
  using S = LegendEntry::Swatch;
  const cv::Point2d l(c.x - kSwatchHalfPx, c.y), r(c.x + kSwatchHalfPx, c.y);
  switch (e.swatch) {
    case S::kLine:
      DrawPolyline(img, {l, r}, e.colour, 2, false);
      break;
    case S::kThickLine:
      DrawPolyline(img, {l, r}, e.colour, 3, false);
      break;
    case S::kDashedLine:
      DrawPolyline(img, {l, r}, e.colour, 2, true);
      break;
    case S::kDot:
      cv::ellipse(img, c, {kSwatchHalfPx - 2, 6}, 0, 0, 360, e.colour, 1, cv::LINE_AA);
      cv::circle(img, c, 3, e.colour, cv::FILLED, cv::LINE_AA);
      break;
    case S::kBand:
      cv::rectangle(img, {c.x - kSwatchHalfPx, c.y - 6}, {c.x + kSwatchHalfPx, c.y + 6}, e.colour,
                    cv::FILLED);
      break;
    case S::kSquare:
      cv::rectangle(img, {c.x - 4, c.y - 4}, {c.x + 4, c.y + 4}, e.colour, 1, cv::LINE_AA);
      break;
    case S::kStar:
      cv::drawMarker(img, c, e.colour, cv::MARKER_STAR, 14, 2, cv::LINE_AA);
      break;
    case S::kCircle:
      cv::circle(img, c, 6, e.colour, 2, cv::LINE_AA);
      break;
    case S::kPatch:
      cv::rectangle(img, {c.x - kSwatchHalfPx, c.y - 6}, {c.x + kSwatchHalfPx, c.y + 6}, e.colour,
                    cv::FILLED);
      cv::rectangle(img, {c.x - kSwatchHalfPx, c.y - 6}, {c.x + kSwatchHalfPx, c.y + 6},
                    {150, 150, 150}, 1);
      break;
    case S::kNone:
      break;
    case S::kPoint:
      cv::circle(img, c, 2, e.colour, cv::FILLED, cv::LINE_AA);
      break;
    case S::kText:
      cv::putText(img, e.sample, {c.x - kSwatchHalfPx, c.y + 5}, kFont, kLegendScale, kWhite, 3,
                  cv::LINE_AA);
      cv::putText(img, e.sample, {c.x - kSwatchHalfPx, c.y + 5}, kFont, kLegendScale, e.colour, 1,
                  cv::LINE_AA);
      break;
  }
}

void DrawLegend(cv::Mat& img, cv::Point origin, int width,
                const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const cv::Rect box(origin.x, origin.y, width, LegendHeight(entries));
  cv::rectangle(img, box, kWhite, cv::FILLED);
  cv::rectangle(img, box, {160, 160, 160}, 1);
  int row = 0;
  for (const auto& e : entries) {
    const int y = origin.y + kLegendPadPx + row * kLegendRowPx + kLegendRowPx / 2;
    DrawSwatch(img, {origin.x + kLegendPadPx + kSwatchHalfPx, y}, e);
    const int text_x = origin.x + TextOffset(e);
    for (const auto& line : Lines(e.label)) {
      const int line_y = origin.y + kLegendPadPx + row * kLegendRowPx + kLegendRowPx / 2;
      PutText(img, line, {text_x, line_y + 5}, kLegendScale);
      ++row;
    }
  }
}

}  // namespace salsa::harness::figure
