#include "harness/figures/scan_figure.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/figures/figure_style.h"

namespace salsa::harness {
namespace {

using figure::LegendEntry;
using Swatch = LegendEntry::Swatch;

constexpr int kTitlePx = 36;
constexpr int kPanelPadPx = 10;
constexpr int kTopPadPx = 8;  // between the title strip and the map

std::vector<LegendEntry> Legend() {
  return {{Swatch::kPatch, figure::kBlack, "true wall: occupied cell of\nthe simulator's grid"},
          {Swatch::kPatch, {254, 254, 254}, "free cell"},
          {Swatch::kPoint, kScanNoisy, "laser return, with noise"},
          {Swatch::kPoint, kScanExact, "laser return, exact"},
          {Swatch::kCircle, kScanRobot, "robot, line: heading"},
          {Swatch::kNone, figure::kBlack, "axes: world x, y in metres"}};
}

bool Finite(const cv::Point2d& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) < 1e6 && std::abs(p.y) < 1e6;
}

}  // namespace

ScanFigureLayout LayoutScanFigure(const ScanFigureInput& in) {
  const bool has_grid = !in.grid.empty() && in.cell_m > 0.0;
  double min_x = in.robot.x_m - 1.0, max_x = in.robot.x_m + 1.0;
  double min_y = in.robot.y_m - 1.0, max_y = in.robot.y_m + 1.0;
  if (has_grid) {
    min_x = in.origin_x_m, max_x = in.origin_x_m + in.grid.cols * in.cell_m;
    min_y = in.origin_y_m, max_y = in.origin_y_m + in.grid.rows * in.cell_m;
  }
  if (!std::isfinite(min_x) || !std::isfinite(min_y)) min_x = min_y = 0.0, max_x = max_y = 1.0;
  ScanFigureLayout L;
  const double px = in.px_per_m > 0.0 ? in.px_per_m : 40.0;
  const int w = std::max(1, static_cast<int>(std::lround((max_x - min_x) * px)));
  const int h = std::max(1, static_cast<int>(std::lround((max_y - min_y) * px)));
  L.frame.rect = {figure::kAxisLeftPx, kTitlePx + kTopPadPx, w, h};
  L.frame.min_x_m = min_x, L.frame.max_y_m = max_y, L.frame.px_per_m = px;
  const std::vector<LegendEntry> legend = Legend();
  const int panel_w = figure::LegendWidth(legend) + 2 * kPanelPadPx;
  const int panel_h = figure::LegendHeight(legend) + kPanelPadPx;
  L.image_size = {L.frame.rect.x + w + panel_w,
                  kTitlePx + kTopPadPx + std::max(h + figure::kAxisBottomPx, panel_h)};
  return L;
}

cv::Mat DrawScanFigure(const ScanFigureInput& in) {
  const ScanFigureLayout L = LayoutScanFigure(in);
  const figure::MapFrame& f = L.frame;
  cv::Mat img(L.image_size, CV_8UC3, figure::kWhite);
  if (!in.grid.empty() && in.cell_m > 0.0) {
    CV_Assert(in.grid.type() == CV_8UC1);
    cv::Mat north_up, scaled, bgr;
    cv::flip(in.grid, north_up, 0);
    cv::resize(north_up, scaled, f.rect.size(), 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(scaled, bgr, cv::COLOR_GRAY2BGR);
    bgr.copyTo(img(f.rect));
  }
  figure::DrawAxisGridLines(img, f);
  cv::rectangle(img, f.rect, {170, 170, 170}, 1);
  const auto dot = [&](const Eigen::Vector2d& p, const cv::Scalar& colour) {
    const cv::Point2d c = f.ToPixel(p);
    if (Finite(c))
      cv::circle(img, figure::Fixed(c), 1 << figure::kShift, colour, cv::FILLED, cv::LINE_AA,
                 figure::kShift);
  };
  for (const auto& p : in.exact_returns_m) dot(p, kScanExact);
  for (const auto& p : in.noisy_returns_m) dot(p, kScanNoisy);
  const cv::Point2d c = f.ToPixel(in.robot.translation());
  if (Finite(c) && std::isfinite(in.robot.theta_rad)) {
    const double r_px = std::max(6.0, 0.2 * f.px_per_m);
    cv::circle(img, figure::Fixed(c), static_cast<int>(std::lround(r_px)) << figure::kShift,
               kScanRobot, 2, cv::LINE_AA, figure::kShift);
    const Eigen::Vector2d tip =
        in.robot.translation() +
        0.4 * Eigen::Vector2d(std::cos(in.robot.theta_rad), std::sin(in.robot.theta_rad));
    figure::DrawPolyline(img, {c, f.ToPixel(tip)}, kScanRobot, 2, false);
  }
  figure::DrawOriginMarker(img, f);
  figure::DrawMapAxes(img, f);

  double scale = 0.6;
  int baseline = 0;
  while (scale > 0.3 &&
         cv::getTextSize(in.title, figure::kFont, scale, 1, &baseline).width > img.cols - 16)
    scale -= 0.05;
  figure::PutText(img, in.title, {8, 24}, scale);
  const int panel_x = f.rect.x + f.rect.width + kPanelPadPx;
  figure::DrawLegend(img, {panel_x, f.rect.y}, img.cols - panel_x - kPanelPadPx, Legend());
  return img;
}

}  // namespace salsa::harness
