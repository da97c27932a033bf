#include "harness/figures/map_figure.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harness/figures/figure_style.h"

namespace salsa::harness {
namespace {

using figure::LegendEntry;
using Swatch = LegendEntry::Swatch;

constexpr int kTitlePx = 36;
constexpr int kPanelPadPx = 10;
constexpr int kScaleBarBlockPx = 50;   // scale bar and its label, below the legend
constexpr double kTruthWallAlpha = 0.55;  // weight of kTruthWall over the built grid
constexpr int kTruthOccupiedBelow = 128;  // truth cells darker than this are walls

struct Extent {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  void Add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    min_x = std::min(min_x, x), max_x = std::max(max_x, x);
    min_y = std::min(min_y, y), max_y = std::max(max_y, y);
  }
  void Add(const Eigen::Vector2d& p) { Add(p.x(), p.y()); }
  void AddGrid(const cv::Mat& g, double cell, double ox, double oy) {
    if (g.empty() || !(cell > 0.0)) return;
    Add(ox, oy);
    Add(ox + g.cols * cell, oy + g.rows * cell);
  }
  bool Empty() const { return !(min_x <= max_x); }
};

int PanelWidth(double px_per_m) { return std::max(230, static_cast<int>(std::ceil(px_per_m)) + 2 * kPanelPadPx + 20); }

std::vector<LegendEntry> LegendFor(const MapFigureInput& in) {
  std::vector<LegendEntry> e;
  if (!in.built_grid.empty()) {
    e.push_back({Swatch::kPatch, {0, 0, 0}, "occupied (built)"});
    e.push_back({Swatch::kPatch, {254, 254, 254}, "free"});
    e.push_back({Swatch::kPatch, {205, 205, 205}, "unknown"});
  }
  if (!in.truth_grid.empty()) {
    const cv::Scalar over_white = figure::kTruthWall * kTruthWallAlpha + figure::kWhite * (1 - kTruthWallAlpha);
    e.push_back({Swatch::kPatch, over_white, "true walls"});
  }
  if (!in.truth_path.empty()) e.push_back({Swatch::kThickLine, figure::kTruth, "true path"});
  if (!in.estimated_path.empty()) e.push_back({Swatch::kLine, figure::kEstimate, "SLAM estimate"});
  if (!in.smoothed_path.empty()) e.push_back({Swatch::kLine, figure::kSmoothed, "smoothed"});
  if (!in.dead_reckoning_path.empty()) e.push_back({Swatch::kDashedLine, figure::kDeadReckoning, "dead reckoning"});
  if (!in.landmarks.empty()) e.push_back({Swatch::kDot, figure::kLandmark, "landmark, 2-sigma"});
  if (!in.truth_objects.empty()) e.push_back({Swatch::kSquare, figure::kTruthObject, "true object"});
  if (!in.loop_closures.empty()) e.push_back({Swatch::kStar, figure::kLoopClosure, "loop closure"});
  if (!in.truth_path.empty() || !in.estimated_path.empty() || !in.dead_reckoning_path.empty())
    e.push_back({Swatch::kCircle, figure::kBlack, "start"});
  return e;
}

// Paints the cells of `grid` over the map's pixels by nearest cell: `paint`
// gets the map pixel and the cell value.
template <typename Paint>
void ForEachCell(const MapFigureLayout& L, const cv::Mat& grid, double cell, double ox, double oy, Paint paint) {
  if (grid.empty() || !(cell > 0.0)) return;
  assert(grid.type() == CV_8UC1);
  std::vector<int> col_of(L.map_rect.width);
  for (int j = 0; j < L.map_rect.width; ++j) {
    const double x = L.min_x_m + (j + 0.5) / L.px_per_m;
    col_of[j] = static_cast<int>(std::floor((x - ox) / cell));
  }
  for (int i = 0; i < L.map_rect.height; ++i) {
    const double y = L.max_y_m - (i + 0.5) / L.px_per_m;
    const int r = static_cast<int>(std::floor((y - oy) / cell));
    if (r < 0 || r >= grid.rows) continue;
    const uchar* row = grid.ptr<uchar>(r);
    for (int j = 0; j < L.map_rect.width; ++j) {
      const int c = col_of[j];
      if (c >= 0 && c < grid.cols) paint(i, j, row[c]);
    }
  }
}

std::vector<cv::Point2d> ToPixels(const MapFigureLayout& L, const std::vector<geometry::Pose2>& path) {
  std::vector<cv::Point2d> px;
  px.reserve(path.size());
  for (const auto& p : path) px.push_back(L.ToPixel(p.translation()));
  return px;
}

bool Finite(const cv::Point2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// The 2σ ellipse: semi-axes of 2 standard deviations along the principal
// axes, 2·sqrt(λ_i) for the eigenvalues λ_i of the covariance. (In 2-D this
// contour, Mahalanobis distance² = 4, holds 1 − e^-2 ≈ 86% of the mass; the 95%
// contour would be sqrt(χ²₂(0.95)) = 2.45 σ.)
void DrawCovarianceEllipse(cv::Mat& img, const MapFigureLayout& L, const Eigen::Vector2d& mean,
                           const Eigen::Matrix2d& covariance) {
  if (!covariance.allFinite()) return;
  const Eigen::Matrix2d sym = 0.5 * (covariance + covariance.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(sym);
  if (eig.info() != Eigen::Success) return;
  const Eigen::Vector2d axes = 2.0 * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  if (axes.maxCoeff() * L.px_per_m < 0.5) return;  // smaller than a pixel: the dot says it all
  constexpr int kSides = 72;
  std::vector<cv::Point> poly;
  for (int k = 0; k < kSides; ++k) {
    const double phi = 2.0 * M_PI * k / kSides;
    const Eigen::Vector2d p = mean + axes(0) * std::cos(phi) * eig.eigenvectors().col(0) +
                              axes(1) * std::sin(phi) * eig.eigenvectors().col(1);
    poly.push_back(figure::Fixed(L.ToPixel(p)));
  }
  cv::polylines(img, poly, true, figure::kLandmark, 1, cv::LINE_AA, figure::kShift);
}

void DrawStart(cv::Mat& img, const MapFigureLayout& L, const MapFigureInput& in) {
  const std::vector<geometry::Pose2>* path = !in.truth_path.empty()       ? &in.truth_path
                                             : !in.estimated_path.empty() ? &in.estimated_path
                                                                          : &in.dead_reckoning_path;
  if (path->empty()) return;
  const geometry::Pose2& s = path->front();
  const cv::Point2d c = L.ToPixel(s.translation());
  if (!Finite(c) || !std::isfinite(s.theta_rad)) return;
  cv::circle(img, figure::Fixed(c), 7 << figure::kShift, figure::kBlack, 2, cv::LINE_AA, figure::kShift);
  const cv::Point2d tip = c + cv::Point2d(std::cos(s.theta_rad), -std::sin(s.theta_rad)) * 16.0;
  figure::DrawPolyline(img, {c, tip}, figure::kBlack, 2, false);
}

void DrawScaleBar(cv::Mat& img, cv::Point left, double px_per_m) {
  const int len = static_cast<int>(std::lround(px_per_m));
  cv::rectangle(img, {left.x, left.y - 3}, {left.x + len, left.y + 3}, figure::kBlack, cv::FILLED);
  figure::PutText(img, "1 m", {left.x, left.y - 10}, 0.5);
}

}  // namespace

cv::Point2d MapFigureLayout::ToPixel(const Eigen::Vector2d& p) const {
  return {map_rect.x + (p.x() - min_x_m) * px_per_m - 0.5, map_rect.y + (max_y_m - p.y()) * px_per_m - 0.5};
}

MapFigureLayout LayoutMapFigure(const MapFigureInput& in) {
  assert(in.px_per_m >= 1);
  Extent e;
  e.AddGrid(in.built_grid, in.cell_m, in.origin_x_m, in.origin_y_m);
  e.AddGrid(in.truth_grid, in.truth_cell_m, in.truth_origin_x_m, in.truth_origin_y_m);
  for (const auto* path : {&in.truth_path, &in.estimated_path, &in.dead_reckoning_path, &in.smoothed_path})
    for (const auto& p : *path) e.Add(p.x_m, p.y_m);
  for (const auto& l : in.landmarks) {
    e.Add(l.position_m);
    if (l.truth_position_m) e.Add(*l.truth_position_m);
  }
  for (const auto& p : in.truth_objects) e.Add(p);
  for (const auto& p : in.loop_closures) e.Add(p);
  if (e.Empty()) e.Add(0.0, 0.0), e.Add(1.0, 1.0);

  MapFigureLayout L;
  L.min_x_m = e.min_x - kMapMarginM, L.max_x_m = e.max_x + kMapMarginM;
  L.min_y_m = e.min_y - kMapMarginM, L.max_y_m = e.max_y + kMapMarginM;
  const double w_m = L.max_x_m - L.min_x_m, h_m = L.max_y_m - L.min_y_m;
  L.px_per_m = std::min<double>(in.px_per_m, kMaxMapSidePx / std::max(w_m, h_m));
  const int map_w = std::max(1, static_cast<int>(std::ceil(w_m * L.px_per_m - 1e-9)));
  const int map_h = std::max(1, static_cast<int>(std::ceil(h_m * L.px_per_m - 1e-9)));
  const int legend_h = figure::LegendHeight(static_cast<int>(LegendFor(in).size()));
  const int panel_h = kPanelPadPx + legend_h + kScaleBarBlockPx;
  L.map_rect = cv::Rect(0, kTitlePx, map_w, map_h);
  L.image_size = cv::Size(map_w + PanelWidth(L.px_per_m), kTitlePx + std::max(map_h, panel_h));
  return L;
}

cv::Mat DrawMapFigure(const MapFigureInput& in) {
  const MapFigureLayout L = LayoutMapFigure(in);
  cv::Mat img(L.image_size, CV_8UC3, figure::kWhite);
  cv::Mat map = img(L.map_rect);

  // Built grid: its grey levels as they are.
  ForEachCell(L, in.built_grid, in.cell_m, in.origin_x_m, in.origin_y_m,
              [&](int i, int j, uchar v) { map.at<cv::Vec3b>(i, j) = cv::Vec3b(v, v, v); });
  // True walls blended over it.
  const cv::Vec3d wall(figure::kTruthWall[0], figure::kTruthWall[1], figure::kTruthWall[2]);
  ForEachCell(L, in.truth_grid, in.truth_cell_m, in.truth_origin_x_m, in.truth_origin_y_m,
              [&](int i, int j, uchar v) {
                if (v >= kTruthOccupiedBelow) return;
                cv::Vec3b& px = map.at<cv::Vec3b>(i, j);
                for (int k = 0; k < 3; ++k)
                  px[k] = cv::saturate_cast<uchar>(kTruthWallAlpha * wall[k] + (1 - kTruthWallAlpha) * px[k]);
              });
  cv::rectangle(img, L.map_rect, {170, 170, 170}, 1);

  // Paths, truth thickest and underneath so an exact estimate still shows both.
  figure::DrawPolyline(img, ToPixels(L, in.dead_reckoning_path), figure::kDeadReckoning, 2, true);
  figure::DrawPolyline(img, ToPixels(L, in.truth_path), figure::kTruth, 3, false);
  figure::DrawPolyline(img, ToPixels(L, in.smoothed_path), figure::kSmoothed, 2, false);
  figure::DrawPolyline(img, ToPixels(L, in.estimated_path), figure::kEstimate, 2, false);

  for (const auto& p : in.truth_objects) {
    const cv::Point2d c = L.ToPixel(p);
    if (!Finite(c)) continue;
    cv::rectangle(img, figure::Fixed(c - cv::Point2d(5, 5)), figure::Fixed(c + cv::Point2d(5, 5)),
                  figure::kTruthObject, 1, cv::LINE_AA, figure::kShift);
  }
  for (const auto& l : in.landmarks) {
    const cv::Point2d c = L.ToPixel(l.position_m);
    if (!Finite(c)) continue;
    if (l.truth_position_m) {
      const cv::Point2d t = L.ToPixel(*l.truth_position_m);
      figure::DrawPolyline(img, {c, t}, figure::kLandmark, 1, false);
      if (Finite(t))
        cv::rectangle(img, figure::Fixed(t - cv::Point2d(5, 5)), figure::Fixed(t + cv::Point2d(5, 5)),
                      figure::kTruthObject, 1, cv::LINE_AA, figure::kShift);
    }
    DrawCovarianceEllipse(img, L, l.position_m, l.covariance);
    cv::circle(img, figure::Fixed(c), 4 << figure::kShift, figure::kLandmark, cv::FILLED, cv::LINE_AA,
               figure::kShift);
    const std::string label = l.label.empty() ? "L" + std::to_string(l.id) : l.label;
    // Right of and below the dot; left of it where it would leave the map.
    int baseline = 0;
    const int text_w = cv::getTextSize(label, figure::kFont, 0.45, 1, &baseline).width;
    const bool fits_right = c.x + 7 + text_w < L.map_rect.x + L.map_rect.width - 2;
    const int text_x = static_cast<int>(c.x) + (fits_right ? 7 : -7 - text_w);
    const int text_y = static_cast<int>(c.y) + (c.y + 20 < L.map_rect.y + L.map_rect.height ? 16 : -8);
    figure::PutHaloText(img, label, {text_x, text_y}, 0.45);
  }
  for (const auto& p : in.loop_closures) {
    const cv::Point2d c = L.ToPixel(p);
    if (!Finite(c) || std::abs(c.x) > 1e6 || std::abs(c.y) > 1e6) continue;
    cv::drawMarker(img, {static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y))},
                   figure::kLoopClosure, cv::MARKER_STAR, 16, 2, cv::LINE_AA);
  }
  DrawStart(img, L, in);

  // Title strip, legend panel and scale bar (drawn last: never covered).
  cv::rectangle(img, {0, 0, img.cols, kTitlePx}, figure::kWhite, cv::FILLED);
  double scale = 0.6;
  int baseline = 0;
  while (scale > 0.3 && cv::getTextSize(in.title, figure::kFont, scale, 1, &baseline).width > img.cols - 16)
    scale -= 0.05;
  figure::PutText(img, in.title, {8, 24}, scale);
  const int panel_x = L.map_rect.x + L.map_rect.width;
  cv::rectangle(img, {panel_x, kTitlePx, img.cols - panel_x, img.rows - kTitlePx}, figure::kWhite, cv::FILLED);
  const std::vector<LegendEntry> legend = LegendFor(in);
  const cv::Point legend_at(panel_x + kPanelPadPx, kTitlePx);
  figure::DrawLegend(img, legend_at, img.cols - legend_at.x - kPanelPadPx, legend);
  const int legend_h = legend.empty() ? 0 : figure::LegendHeight(static_cast<int>(legend.size()));
  DrawScaleBar(img, {legend_at.x + 10, kTitlePx + legend_h + kScaleBarBlockPx - 12}, L.px_per_m);
  return img;
}

}  // namespace salsa::harness
