#include "harness/io/colour_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "harness/io/caption_strip.h"

namespace salsa::harness {
namespace {

constexpr double kLabelScale = 0.42;
constexpr int kPadPx = 8;
constexpr int kBarThickPx = 14;

double Unit(const ColourScale& s, double v) {
  if (!(s.hi > s.lo) || !std::isfinite(v)) return 0.0;
  return std::clamp((v - s.lo) / (s.hi - s.lo), 0.0, 1.0);
}

std::vector<double> TicksOf(const ColourScale& s) {
  if (!s.ticks.empty()) return s.ticks;
  return {s.lo, 0.5 * (s.lo + s.hi), s.hi};
}

int DecimalsFor(const std::vector<double>& ticks) {
  for (int d = 0; d < 2; ++d) {
    const double f = std::pow(10.0, d);
    bool all = true;
    for (double t : ticks) all = all && std::abs(t * f - std::round(t * f)) < 1e-6;
    if (all) return d;
  }
  return 2;
}

cv::Vec3b HueColour(double hue_deg) {
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(std::clamp(hue_deg, 0.0, 359.0) / 2.0, 255, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

std::string WithUnit(const std::string& caption, const std::string& unit) {
  return unit.empty() ? caption : caption + " (" + unit + ")";
}

}  // namespace

cv::Vec3b ScaleColour(const ColourScale& s, double value) {
  const int level = static_cast<int>(std::lround(Unit(s, value) * 255.0));
  if (s.colormap < 0)
    return {static_cast<uchar>(level), static_cast<uchar>(level), static_cast<uchar>(level)};
  cv::Mat grey(1, 1, CV_8U, cv::Scalar(level)), colour;
  cv::applyColorMap(grey, colour, s.colormap);
  return colour.at<cv::Vec3b>(0, 0);
}

std::string ScaleTickLabel(const ColourScale& s, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", DecimalsFor(TicksOf(s)), value);
  return buf;
}

cv::Mat HorizontalColourBar(const ColourScale& s, int width, const std::string& caption) {
  width = std::max(width, kMinBarStripWidthPx);
  const int height = kBarStripPx + (s.hue_band ? kHueBandPx : 0);
  cv::Mat img(height, width, CV_8UC3, cv::Scalar::all(255));
  PutCaptionText(img, WithUnit(caption, s.unit), {kPadPx, 14}, kLabelScale);
  const int x0 = kPadPx + 4, x1 = width - kPadPx - 4, y0 = 20;
  for (int x = x0; x <= x1; ++x) {
    const double v = s.lo + (s.hi - s.lo) * (x - x0) / std::max(1, x1 - x0);
    cv::line(img, {x, y0}, {x, y0 + kBarThickPx - 1}, cv::Scalar(ScaleColour(s, v)), 1);
    if (s.hue_band)
      cv::line(img, {x, y0 + kBarThickPx}, {x, y0 + kBarThickPx + kHueBandPx - 1},
               cv::Scalar(HueColour(v)), 1);
  }
  const int bar_bottom = y0 + kBarThickPx + (s.hue_band ? kHueBandPx : 0);
  cv::rectangle(img, {x0 - 1, y0 - 1}, {x1 + 1, bar_bottom}, cv::Scalar(120, 120, 120), 1);
  for (double t : TicksOf(s)) {
    const int x = x0 + static_cast<int>(std::lround(Unit(s, t) * (x1 - x0)));
    cv::line(img, {x, bar_bottom}, {x, bar_bottom + 3}, kCaptionInk, 1);
    const std::string label = ScaleTickLabel(s, t);
    const int w = CaptionTextWidth(label, kLabelScale);
    const int lx = std::clamp(x - w / 2, 1, width - w - 1);
    PutCaptionText(img, label, {lx, bar_bottom + 16}, kLabelScale);
  }
  return img;
}

cv::Mat VerticalColourBar(const ColourScale& s, int height,
                          const std::vector<std::string>& caption) {
  const int caption_h = 18 * static_cast<int>(caption.size()) + 6;
  height = std::max(height, caption_h + 80);
  cv::Mat img(height, kVerticalBarPanelPx, CV_8UC3, cv::Scalar::all(255));
  for (size_t i = 0; i < caption.size(); ++i)
    PutCaptionText(img, caption[i], {kPadPx, 16 + 18 * static_cast<int>(i)}, kLabelScale);
  const int x0 = kPadPx + 2, x1 = x0 + kBarThickPx + 4, y_top = caption_h + 8,
            y_bottom = height - 12;
  for (int y = y_top; y <= y_bottom; ++y) {
    const double v = s.hi - (s.hi - s.lo) * (y - y_top) / std::max(1, y_bottom - y_top);
    cv::line(img, {x0, y}, {x1, y}, cv::Scalar(ScaleColour(s, v)), 1);
  }
  cv::rectangle(img, {x0 - 1, y_top - 1}, {x1 + 1, y_bottom + 1}, cv::Scalar(120, 120, 120), 1);
  for (double t : TicksOf(s)) {
    const int y = y_bottom - static_cast<int>(std::lround(Unit(s, t) * (y_bottom - y_top)));
    cv::line(img, {x1 + 1, y}, {x1 + 5, y}, kCaptionInk, 1);
    PutCaptionText(img, ScaleTickLabel(s, t) + (s.unit.empty() ? "" : " " + s.unit),
                   {x1 + 8, y + 5}, kLabelScale);
  }
  return img;
}

}  // namespace salsa::harness
