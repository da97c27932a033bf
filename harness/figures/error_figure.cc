#include "harness/figures/error_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "harness/figures/figure_style.h"

namespace salsa::harness {
namespace {

using figure::LegendEntry;
using Swatch = LegendEntry::Swatch;

constexpr int kTitlePx = 36;
constexpr int kLegendPx = 28;
constexpr int kLeftPx = 72, kRightPx = 24;
constexpr int kHeadingPx = 24;    // plot name above each plot
constexpr int kTickLabelPx = 24;  // x tick labels below each plot
constexpr int kXLabelPx = 30;     // "distance travelled (m)" at the bottom

const cv::Scalar kSigmaEdge{140, 140, 240};

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void Add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool Empty() const { return !(lo <= hi); }
};

// The axis over [lo, hi]: widened to whole ticks.
struct Axis {
  double lo = 0.0, hi = 1.0;
  figure::Ticks ticks;
};
Axis MakeAxis(Range r, bool include_zero, double headroom) {
  if (r.Empty()) r.lo = 0.0, r.hi = 1.0;
  if (include_zero) r.lo = std::min(r.lo, 0.0), r.hi = std::max(r.hi, 0.0);
  if (!(r.hi - r.lo > 1e-12 * std::max(1.0, std::abs(r.hi)))) r.hi = r.lo + 1.0;
  r.hi += headroom * (r.hi - r.lo);
  const figure::TickRange t = figure::WholeTicks(r.lo, r.hi);
  return {t.lo, t.hi, t.ticks};
}

double At(const std::vector<double>& v, size_t i) {
  return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
}

struct Plot {
  cv::Rect rect;
  Axis x, y;
  cv::Point2d ToPixel(double xv, double yv) const {
    return {rect.x + (xv - x.lo) / (x.hi - x.lo) * (rect.width - 1),
            rect.y + rect.height - 1 - (yv - y.lo) / (y.hi - y.lo) * (rect.height - 1)};
  }
};

std::vector<cv::Point2d> Series(const Plot& p, const std::vector<double>& d,
                                const std::vector<double>& v) {
  std::vector<cv::Point2d> pts;
  if (v.empty()) return pts;
  for (size_t i = 0; i < d.size(); ++i) {
    const double y = At(v, i);
    pts.push_back(std::isfinite(d[i]) && std::isfinite(y) ? p.ToPixel(d[i], y)
                                                          : cv::Point2d(NAN, NAN));
  }
  return pts;
}

// The band between lower(σ) and σ for each run of finite samples.
void DrawBand(cv::Mat& img, const Plot& p, const std::vector<double>& d,
              const std::vector<double>& sigma, bool symmetric) {
  std::vector<cv::Point2d> upper, lower;
  auto flush = [&] {
    if (upper.size() >= 2) {
      std::vector<cv::Point> poly;
      for (const auto& q : upper) poly.push_back(figure::Fixed(q));
      for (auto it = lower.rbegin(); it != lower.rend(); ++it) poly.push_back(figure::Fixed(*it));
      cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, figure::kSigmaBand, cv::LINE_AA,
                   figure::kShift);
      figure::DrawPolyline(img, upper, kSigmaEdge, 1, true);
      if (symmetric) figure::DrawPolyline(img, lower, kSigmaEdge, 1, true);
    }
    upper.clear(), lower.clear();
  };
  for (size_t i = 0; i < d.size(); ++i) {
    const double s = At(sigma, i);
    if (!std::isfinite(d[i]) || !std::isfinite(s)) {
      flush();
      continue;
    }
    upper.push_back(p.ToPixel(d[i], s));
    lower.push_back(p.ToPixel(d[i], symmetric ? -s : 0.0));
  }
  flush();
}

void DrawAxes(cv::Mat& img, const Plot& p) {
  for (double t : p.x.ticks.values) {
    const int u = static_cast<int>(std::lround(p.ToPixel(t, 0).x));
    cv::line(img, {u, p.rect.y}, {u, p.rect.y + p.rect.height - 1}, figure::kGridLine, 1);
  }
  for (double t : p.y.ticks.values) {
    const int v = static_cast<int>(std::lround(p.ToPixel(0, t).y));
    cv::line(img, {p.rect.x, v}, {p.rect.x + p.rect.width - 1, v}, figure::kGridLine, 1);
  }
}

void DrawFrameAndLabels(cv::Mat& img, const Plot& p, const std::string& name) {
  cv::rectangle(img, p.rect, figure::kBlack, 1);
  int baseline = 0;
  for (double t : p.x.ticks.values) {
    const int u = static_cast<int>(std::lround(p.ToPixel(t, 0).x));
    const int bottom = p.rect.y + p.rect.height - 1;
    cv::line(img, {u, bottom}, {u, bottom + 5}, figure::kBlack, 1);
    const std::string s = figure::FormatTick(t, p.x.ticks.step);
    const int w = cv::getTextSize(s, figure::kFont, 0.45, 1, &baseline).width;
    figure::PutText(img, s, {u - w / 2, bottom + 20}, 0.45);
  }
  for (double t : p.y.ticks.values) {
    const int v = static_cast<int>(std::lround(p.ToPixel(0, t).y));
    cv::line(img, {p.rect.x - 5, v}, {p.rect.x, v}, figure::kBlack, 1);
    const std::string s = figure::FormatTick(t, p.y.ticks.step);
    const int w = cv::getTextSize(s, figure::kFont, 0.45, 1, &baseline).width;
    figure::PutText(img, s, {p.rect.x - 8 - w, v + 5}, 0.45);
  }
  figure::PutText(img, name, {p.rect.x, p.rect.y - 8}, 0.5);
}

bool AnyNegative(const std::vector<double>& a, const std::vector<double>& b) {
  const auto neg = [](double v) { return v < 0.0; };
  return std::any_of(a.begin(), a.end(), neg) || std::any_of(b.begin(), b.end(), neg);
}

void DrawPlot(cv::Mat& img, const Plot& p, const std::vector<double>& d,
              const std::vector<double>& slam, const std::vector<double>& dr,
              const std::vector<double>& sigma, bool symmetric, const std::string& name) {
  DrawBand(img, p, d, sigma, symmetric);
  DrawAxes(img, p);
  if (p.y.lo < 0.0 && p.y.hi > 0.0) {
    const int v = static_cast<int>(std::lround(p.ToPixel(0, 0).y));
    cv::line(img, {p.rect.x, v}, {p.rect.x + p.rect.width - 1, v}, {150, 150, 150}, 1);
  }
  figure::DrawPolyline(img, Series(p, d, dr), figure::kDeadReckoning, 2, true);
  figure::DrawPolyline(img, Series(p, d, slam), figure::kEstimate, 2, false);
  DrawFrameAndLabels(img, p, name);
}

}  // namespace

ErrorFigureLayout LayoutErrorFigure(const ErrorFigureInput& in) {
  ErrorFigureLayout L;
  L.image_size = cv::Size(std::max(400, in.size_px.width), std::max(300, in.size_px.height));
  const int top = kTitlePx + kLegendPx;
  const int block = (L.image_size.height - top - kXLabelPx) / 2;
  const int plot_h = block - kHeadingPx - kTickLabelPx;
  const int plot_w = L.image_size.width - kLeftPx - kRightPx;
  L.position_plot = cv::Rect(kLeftPx, top + kHeadingPx, plot_w, plot_h);
  L.heading_plot = cv::Rect(kLeftPx, top + block + kHeadingPx, plot_w, plot_h);
  return L;
}

cv::Mat DrawErrorFigure(const ErrorFigureInput& in) {
  const ErrorFigureLayout L = LayoutErrorFigure(in);
  cv::Mat img(L.image_size, CV_8UC3, figure::kWhite);
  const std::vector<double>& d = in.distance_m;

  Range xr;
  for (double v : d) xr.Add(v);
  const bool heading_signed = AnyNegative(in.slam_heading_error_deg, in.dr_heading_error_deg);
  const bool position_signed = AnyNegative(in.slam_position_error_m, in.dr_position_error_m);
  const auto y_range = [&](const std::vector<double>& a, const std::vector<double>& b,
                           const std::vector<double>& sigma, bool symmetric) {
    Range r;
    for (size_t i = 0; i < d.size(); ++i) {
      if (!std::isfinite(d[i])) continue;
      r.Add(At(a, i)), r.Add(At(b, i)), r.Add(At(sigma, i));
      if (symmetric) r.Add(-At(sigma, i));
    }
    return r;
  };
  const Axis x = MakeAxis(xr, false, 0.0);
  const Plot pos{L.position_plot, x,
                 MakeAxis(y_range(in.slam_position_error_m, in.dr_position_error_m,
                                  in.sigma2_position_m, position_signed),
                          true, 0.05)};
  const Plot head{L.heading_plot, x,
                  MakeAxis(y_range(in.slam_heading_error_deg, in.dr_heading_error_deg,
                                   in.sigma2_heading_deg, heading_signed),
                           true, 0.05)};
  DrawPlot(img, pos, d, in.slam_position_error_m, in.dr_position_error_m, in.sigma2_position_m,
           position_signed, "position error (m)");
  DrawPlot(img, head, d, in.slam_heading_error_deg, in.dr_heading_error_deg, in.sigma2_heading_deg,
           heading_signed, "heading error (deg)");

  if (xr.Empty()) {
    for (const cv::Rect& r : {L.position_plot, L.heading_plot})
      figure::PutText(img, "no samples", {r.x + r.width / 2 - 50, r.y + r.height / 2}, 0.6);
  }
  figure::PutText(img, in.title, {8, 24}, 0.6);
  int baseline = 0;
  const std::string xlabel = "distance travelled (m)";
  const int w = cv::getTextSize(xlabel, figure::kFont, 0.5, 1, &baseline).width;
  figure::PutText(img, xlabel, {kLeftPx + (L.position_plot.width - w) / 2, img.rows - 10}, 0.5);

  // One horizontal legend row under the title.
  std::vector<LegendEntry> legend{{Swatch::kLine, figure::kEstimate, "SLAM"}};
  if (!in.dr_position_error_m.empty() || !in.dr_heading_error_deg.empty())
    legend.push_back({Swatch::kDashedLine, figure::kDeadReckoning, "dead reckoning"});
  if (!in.sigma2_position_m.empty() || !in.sigma2_heading_deg.empty())
    legend.push_back({Swatch::kBand, figure::kSigmaBand, "SLAM 2-sigma bound"});
  int u = kLeftPx;
  const int v = kTitlePx + kLegendPx / 2;
  for (const auto& e : legend) {
    figure::DrawSwatch(img, {u + 12, v}, e);
    figure::PutText(img, e.label, {u + 32, v + 5}, 0.45);
    u += 32 + cv::getTextSize(e.label, figure::kFont, 0.45, 1, &baseline).width + 24;
  }
  return img;
}

}  // namespace salsa::harness
