#include "harness/figures/map_figure.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harness/figures/axes.h"
#include "harness/figures/figure_style.h"
#include "harness/figures/label_placement.h"

namespace salsa::harness {
namespace {

using figure::LegendEntry;
using Swatch = LegendEntry::Swatch;

constexpr int kTitlePx = 36;
constexpr int kTopPadPx = 8;  // between the title strip and the map
constexpr int kPanelPadPx = 10;
constexpr double kLabelScale = 0.45;      // landmark labels
constexpr int kScaleBarBlockPx = 50;      // scale bar and its label, below the legend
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

std::vector<LegendEntry> LegendFor(const MapFigureInput& in) {
  std::vector<LegendEntry> e;
  if (!in.built_grid.empty()) {
    e.push_back({Swatch::kPatch, {0, 0, 0}, "occupied cell of the grid the\nrobot built (laser)"});
    e.push_back({Swatch::kPatch, {254, 254, 254}, "free cell (laser passed through)"});
    e.push_back({Swatch::kPatch, {205, 205, 205}, "unknown cell (never seen)"});
  }
  if (!in.truth_grid.empty()) {
    const cv::Scalar over_white =
        figure::kTruthWall * kTruthWallAlpha + figure::kWhite * (1 - kTruthWallAlpha);
    e.push_back(
        {Swatch::kPatch, over_white,
         in.built_grid.empty()
             ? "true walls (simulator)"
             : "true walls (simulator); dark cells\nbeside one: a wall built off its place"});
    if (!in.built_grid.empty())
      e.push_back({Swatch::kPatch, figure::kTruthWall * kTruthWallAlpha,
                   "true wall the robot built in place"});
  }
  if (!in.truth_path.empty())
    e.push_back({Swatch::kThickLine, figure::kTruth, "true path (simulator)"});
  if (!in.estimated_path.empty())
    e.push_back({Swatch::kLine, figure::kEstimate, "SLAM estimate (online)"});
  if (!in.smoothed_path.empty())
    e.push_back({Swatch::kLine, figure::kSmoothed, "smoothed estimate (RTS)"});
  if (!in.dead_reckoning_path.empty())
    e.push_back({Swatch::kDashedLine, figure::kDeadReckoning, "dead reckoning (odometry only)"});
  if (!in.landmarks.empty())
    e.push_back({Swatch::kDot, figure::kLandmark, "landmark estimate, 2-sigma ellipse"});
  const auto any = [&](auto pred) {
    return std::any_of(in.landmarks.begin(), in.landmarks.end(), pred);
  };
  if (any([](const MapLandmark& l) { return l.truth_position_m.has_value(); }))
    e.push_back({Swatch::kLine, figure::kLandmark, "thin line: landmark to its true object"});
  if (!in.truth_objects.empty() ||
      any([](const MapLandmark& l) { return l.truth_position_m.has_value(); }))
    e.push_back({Swatch::kSquare, figure::kTruthObject, "true object position (simulator)"});
  if (any([](const MapLandmark& l) { return !l.label.empty(); }))
    e.push_back({Swatch::kText, figure::kText,
                 "landmark 7, detected on the\ntrue object named chart", "L7 chart"});
  if (any([](const MapLandmark& l) { return l.label.empty(); }))
    e.push_back({Swatch::kText, figure::kText,
                 "landmark 7, detected on no true\nobject: a false landmark", "L7"});
  if (!in.loop_closures.empty())
    e.push_back({Swatch::kStar, figure::kLoopClosure, "loop closure (true robot position)"});
  if (!in.truth_path.empty() || !in.estimated_path.empty() || !in.dead_reckoning_path.empty())
    e.push_back({Swatch::kCircle, figure::kBlack, "start, tick: heading"});
  e.push_back({Swatch::kText, figure::kText, "world origin; axes: x, y in metres", "0,0"});
  return e;
}

int PanelWidth(const MapFigureInput& in, double px_per_m) {
  return std::max(figure::LegendWidth(LegendFor(in)), static_cast<int>(std::ceil(px_per_m)) + 20) +
         2 * kPanelPadPx;
}

figure::MapFrame FrameOf(const MapFigureLayout& L) {
  return {L.map_rect, L.min_x_m, L.max_y_m, L.px_per_m};
}

// The index of the cell holding `cells` (a coordinate in cell units) among
// `n`, or -1 outside them (NaN included): range-checked as a double before it
// becomes an int, which would be undefined for a wild value (clang's UBSan).
int CellIndex(double cells, int n) {
  const double k = std::floor(cells);
  return k >= 0.0 && k < n ? static_cast<int>(k) : -1;
}

// Paints the cells of `grid` over the map's pixels by nearest cell: `paint`
// gets the map pixel and the cell value.
template <typename Paint>
void ForEachCell(const MapFigureLayout& L, const cv::Mat& grid, double cell, double ox, double oy,
                 Paint paint) {
  if (grid.empty() || !(cell > 0.0)) return;
  assert(grid.type() == CV_8UC1);
  std::vector<int> col_of(L.map_rect.width);
  for (int j = 0; j < L.map_rect.width; ++j) {
    const double x = L.min_x_m + (j + 0.5) / L.px_per_m;
    col_of[j] = CellIndex((x - ox) / cell, grid.cols);
  }
  for (int i = 0; i < L.map_rect.height; ++i) {
    const double y = L.max_y_m - (i + 0.5) / L.px_per_m;
    const int r = CellIndex((y - oy) / cell, grid.rows);
    if (r < 0) continue;
    const uchar* row = grid.ptr<uchar>(r);
    for (int j = 0; j < L.map_rect.width; ++j) {
      const int c = col_of[j];
      if (c >= 0 && c < grid.cols) paint(i, j, row[c]);
    }
  }
}

std::vector<cv::Point2d> ToPixels(const MapFigureLayout& L,
                                  const std::vector<geometry::Pose2>& path) {
  std::vector<cv::Point2d> px;
  px.reserve(path.size());
  for (const auto& p : path) px.push_back(L.ToPixel(p.translation()));
  return px;
}

bool Finite(const cv::Point2d& p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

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
  cv::circle(img, figure::Fixed(c), 7 << figure::kShift, figure::kBlack, 2, cv::LINE_AA,
             figure::kShift);
  const cv::Point2d tip = c + cv::Point2d(std::cos(s.theta_rad), -std::sin(s.theta_rad)) * 16.0;
  figure::DrawPolyline(img, {c, tip}, figure::kBlack, 2, false);
}

void DrawScaleBar(cv::Mat& img, cv::Point left, double px_per_m) {
  const int len = static_cast<int>(std::lround(px_per_m));
  cv::rectangle(img, {left.x, left.y - 3}, {left.x + len, left.y + 3}, figure::kBlack, cv::FILLED);
  figure::PutText(img, "1 m", {left.x, left.y - 10}, 0.5);
}

std::string LabelOf(const MapLandmark& l) {
  return l.label.empty() ? "L" + std::to_string(l.id) : l.label;
}

// The rectangle of a mark centred on `c`, `half` pixels each side.
cv::Rect MarkRect(const cv::Point2d& c, int half) {
  return {static_cast<int>(std::lround(c.x)) - half, static_cast<int>(std::lround(c.y)) - half,
          2 * half + 1, 2 * half + 1};
}

}  // namespace

std::vector<figure::PlacedLabel> PlaceLandmarkLabels(const MapFigureInput& in,
                                                     const MapFigureLayout& L) {
  std::vector<figure::LabelRequest> requests;
  std::vector<cv::Rect> reserved;
  for (const auto& l : in.landmarks) {
    const cv::Point2d c = L.ToPixel(l.position_m);
    int baseline = 0;
    const cv::Size s = cv::getTextSize(LabelOf(l), figure::kFont, kLabelScale, 1, &baseline);
    requests.push_back({c, {s.width + 2, s.height + baseline + 2}});
    if (Finite(c)) reserved.push_back(MarkRect(c, 4));  // the dots stay visible
  }
  for (const auto& p : in.truth_objects)
    if (const cv::Point2d c = L.ToPixel(p); Finite(c)) reserved.push_back(MarkRect(c, 5));
  if (const cv::Rect o = figure::OriginMarkerBounds(FrameOf(L)); !o.empty()) reserved.push_back(o);
  return figure::PlaceLabels(requests, L.map_rect, reserved);
}

namespace {

void DrawLandmarkLabels(cv::Mat& img, const MapFigureLayout& L, const MapFigureInput& in) {
  const std::vector<figure::PlacedLabel> placed = PlaceLandmarkLabels(in, L);
  for (size_t i = 0; i < in.landmarks.size(); ++i) {
    const cv::Point2d c = L.ToPixel(in.landmarks[i].position_m);
    if (!Finite(c) || !placed[i].moved) continue;
    const cv::Point2d end = figure::NearestPointOnBox(placed[i].box, c);
    figure::DrawPolyline(img, {c, end}, {110, 110, 110}, 1, false);
  }
  for (size_t i = 0; i < in.landmarks.size(); ++i) {
    if (!Finite(L.ToPixel(in.landmarks[i].position_m))) continue;
    const cv::Rect& b = placed[i].box;
    int baseline = 0;
    const std::string label = LabelOf(in.landmarks[i]);
    const cv::Size s = cv::getTextSize(label, figure::kFont, kLabelScale, 1, &baseline);
    figure::PutHaloText(img, label, {b.x + 1, b.y + 1 + s.height}, kLabelScale);
  }
}

}  // namespace

cv::Point2d MapFigureLayout::ToPixel(const Eigen::Vector2d& p) const {
  return FrameOf(*this).ToPixel(p);
}

MapFigureLayout LayoutMapFigure(const MapFigureInput& in) {
  assert(in.px_per_m >= 1);
  Extent e;
  e.AddGrid(in.built_grid, in.cell_m, in.origin_x_m, in.origin_y_m);
  e.AddGrid(in.truth_grid, in.truth_cell_m, in.truth_origin_x_m, in.truth_origin_y_m);
  for (const auto* path :
       {&in.truth_path, &in.estimated_path, &in.dead_reckoning_path, &in.smoothed_path})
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
  const int panel_h = figure::LegendHeight(LegendFor(in)) + kScaleBarBlockPx;
  L.map_rect = cv::Rect(figure::kAxisLeftPx, kTitlePx + kTopPadPx, map_w, map_h);
  L.image_size = cv::Size(L.map_rect.x + map_w + PanelWidth(in, L.px_per_m),
                          L.map_rect.y + std::max(map_h + figure::kAxisBottomPx, panel_h));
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
                  px[k] = cv::saturate_cast<uchar>(kTruthWallAlpha * wall[k] +
                                                   (1 - kTruthWallAlpha) * px[k]);
              });
  figure::DrawAxisGridLines(img, FrameOf(L));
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
        cv::rectangle(img, figure::Fixed(t - cv::Point2d(5, 5)),
                      figure::Fixed(t + cv::Point2d(5, 5)), figure::kTruthObject, 1, cv::LINE_AA,
                      figure::kShift);
    }
    DrawCovarianceEllipse(img, L, l.position_m, l.covariance);
    cv::circle(img, figure::Fixed(c), 4 << figure::kShift, figure::kLandmark, cv::FILLED,
               cv::LINE_AA, figure::kShift);
  }
  for (const auto& p : in.loop_closures) {
    const cv::Point2d c = L.ToPixel(p);
    if (!Finite(c) || std::abs(c.x) > 1e6 || std::abs(c.y) > 1e6) continue;
    cv::drawMarker(img, {static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y))},
                   figure::kLoopClosure, cv::MARKER_STAR, 16, 2, cv::LINE_AA);
  }
  DrawStart(img, L, in);
  figure::DrawOriginMarker(img, FrameOf(L));
  DrawLandmarkLabels(img, L, in);
  // The axis margins (left of and below the map) cleared of what spilled over, then the axes.
  const int map_bottom = L.map_rect.y + L.map_rect.height;
  cv::rectangle(img, {0, L.map_rect.y, L.map_rect.x, img.rows - L.map_rect.y}, figure::kWhite,
                cv::FILLED);
  cv::rectangle(img, {0, map_bottom, L.map_rect.x + L.map_rect.width, img.rows - map_bottom},
                figure::kWhite, cv::FILLED);
  figure::DrawMapAxes(img, FrameOf(L));

  // Title strip, legend panel and scale bar (drawn last: never covered).
  cv::rectangle(img, {0, 0, img.cols, kTitlePx + kTopPadPx}, figure::kWhite, cv::FILLED);
  double scale = 0.6;
  int baseline = 0;
  while (scale > 0.3 &&
         cv::getTextSize(in.title, figure::kFont, scale, 1, &baseline).width > img.cols - 16)
    scale -= 0.05;
  figure::PutText(img, in.title, {8, 24}, scale);
  const int panel_x = L.map_rect.x + L.map_rect.width + 1;
  cv::rectangle(img, {panel_x, L.map_rect.y, img.cols - panel_x, img.rows - L.map_rect.y},
                figure::kWhite, cv::FILLED);
  const std::vector<LegendEntry> legend = LegendFor(in);
  const cv::Point legend_at(panel_x + kPanelPadPx - 1, L.map_rect.y);
  figure::DrawLegend(img, legend_at, img.cols - legend_at.x - kPanelPadPx, legend);
  DrawScaleBar(
      img, {legend_at.x + 10, L.map_rect.y + figure::LegendHeight(legend) + kScaleBarBlockPx - 12},
      L.px_per_m);
  return img;
}

}  // namespace salsa::harness
