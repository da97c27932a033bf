#include "harness/sweep_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "harness/figures/figure_style.h"
#include "harness/io/number_format.h"
#include "harness/stats/descriptive.h"

namespace salsa::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Layout shared by every sweep figure.
constexpr int kTitlePx = 34;      // title baseline band
constexpr int kLegendRowPx = 24;  // one row of the horizontal legend
constexpr int kLeftPx = 96;       // y tick labels and the rotated y label
constexpr int kRightPx = 28;
constexpr int kTickLabelPx = 24;  // x tick labels below the plot
constexpr int kXLabelPx = 30;     // x axis title
constexpr int kKeyRowPx = 18;     // one row of a variant key
constexpr double kTickScale = 0.45;

const cv::Scalar kBoxFill{245, 226, 200};         // light blue
const cv::Scalar kBoxEdge{110, 80, 40};           // dark blue-grey
const cv::Scalar kMedian{0, 0, 0};                // black
const cv::Scalar kPoints = figure::kLandmark;     // teal
const cv::Scalar kBound = figure::kEstimate;      // red, dashed
const cv::Scalar kAnees{200, 90, 20};             // blue
const cv::Scalar kChi2 = figure::kDeadReckoning;  // grey, dashed
const cv::Scalar kReference = figure::kTruth;     // green
const cv::Scalar kParetoFront = figure::kEstimate;
const cv::Scalar kParetoOther{150, 150, 150};

bool Finite(double v) {
  return std::isfinite(v);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(),
         hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (Finite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool Empty() const { return !(lo <= hi); }
};

struct Axis {
  double lo = 0.0, hi = 1.0;  // log: of log10
  figure::Ticks ticks;        // log: the exponents
  bool log = false;
};

// A linear axis over r widened to whole ticks; zero included when the data
// are non-negative and zero is not far below them.
Axis LinearAxis(Range r, double headroom, bool allow_zero = true) {
  if (r.Empty()) r.lo = 0.0, r.hi = 1.0;
  if (allow_zero && r.lo >= 0.0 && r.lo <= 0.5 * r.hi) r.lo = 0.0;
  if (!(r.hi - r.lo > 1e-12 * std::max(1.0, std::abs(r.hi)))) {
    const double pad = r.hi != 0.0 ? 0.5 * std::abs(r.hi) : 0.5;
    r.lo = r.lo >= 0.0 && r.lo - pad < 0.0 && allow_zero ? 0.0 : r.lo - pad;
    r.hi += pad;
  }
  const double span = r.hi - r.lo;
  r.hi += headroom * span;
  if (r.lo != 0.0) r.lo -= headroom * span;
  const figure::TickRange t = figure::WholeTicks(r.lo, r.hi);
  Axis a;
  a.lo = t.lo, a.hi = t.hi, a.ticks = t.ticks;
  return a;
}

// A log10 axis over [lo, hi] (both > 0), whole decades.
Axis LogAxis(double lo, double hi) {
  Axis a;
  a.log = true;
  a.lo = std::floor(std::log10(lo) + 1e-9);
  a.hi = std::ceil(std::log10(hi) - 1e-9);
  if (a.hi <= a.lo) a.hi = a.lo + 1.0;
  a.ticks.step = 1.0;
  for (double k = a.lo; k <= a.hi + 1e-9; k += 1.0) a.ticks.values.push_back(k);
  return a;
}

PlotArea MakeArea(const cv::Rect& rect, const Axis& x, const Axis& y) {
  PlotArea p;
  p.rect = rect;
  p.x_lo = x.lo, p.x_hi = x.hi;
  p.y_lo = y.lo, p.y_hi = y.hi;
  p.log_y = y.log;
  return p;
}

cv::Point2d Px(const PlotArea& p, double x, double y) {
  return {p.XToPixel(x), p.YToPixel(y)};
}

int TextWidth(const std::string& s, double scale) {
  int baseline = 0;
  return cv::getTextSize(s, figure::kFont, scale, 1, &baseline).width;
}

// Text turned 90° counter-clockwise (reading upward), centred on `centre`.
void PutVerticalText(cv::Mat& img, const std::string& text, cv::Point centre, double scale) {
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(text, figure::kFont, scale, 1, &baseline);
  cv::Mat strip(sz.height + baseline + 4, sz.width + 4, CV_8UC3, figure::kWhite);
  figure::PutText(strip, text, {2, sz.height + 2}, scale);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect dst(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows);
  const cv::Rect clipped = dst & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped.empty()) return;
  turned(cv::Rect(clipped.x - dst.x, clipped.y - dst.y, clipped.width, clipped.height))
      .copyTo(img(clipped));
}

// One entry of the horizontal legend under the title.
struct Key {
  enum class Kind { kLine, kDashed, kDot, kBox, kBigDot } kind;
  cv::Scalar colour;
  std::string label;
};

void DrawKeySwatch(cv::Mat& img, cv::Point c, const Key& k) {
  const cv::Point2d l(c.x - 12, c.y), r(c.x + 12, c.y);
  switch (k.kind) {
    case Key::Kind::kLine:
      figure::DrawPolyline(img, {l, r}, k.colour, 2, false);
      break;
    case Key::Kind::kDashed:
      figure::DrawPolyline(img, {l, r}, k.colour, 2, true);
      break;
    case Key::Kind::kDot:
      cv::circle(img, c, 3, k.colour, cv::FILLED, cv::LINE_AA);
      break;
    case Key::Kind::kBigDot:
      cv::circle(img, c, 6, k.colour, cv::FILLED, cv::LINE_AA);
      break;
    case Key::Kind::kBox:
      cv::rectangle(img, {c.x - 10, c.y - 7}, {c.x + 10, c.y + 7}, kBoxFill, cv::FILLED);
      cv::rectangle(img, {c.x - 10, c.y - 7}, {c.x + 10, c.y + 7}, kBoxEdge, 1);
      break;
  }
}

// Rows needed for `keys` laid out left to right within `width`.
std::vector<std::vector<Key>> KeyRows(const std::vector<Key>& keys, int width) {
  std::vector<std::vector<Key>> rows(1);
  int x = 0;
  for (const auto& k : keys) {
    const int w = 32 + TextWidth(k.label, kTickScale) + 18;
    if (x > 0 && x + w > width) rows.emplace_back(), x = 0;
    rows.back().push_back(k);
    x += w;
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

void DrawKeys(cv::Mat& img, const std::vector<std::vector<Key>>& rows, int left, int top) {
  for (size_t r = 0; r < rows.size(); ++r) {
    int x = left;
    const int y = top + static_cast<int>(r) * kLegendRowPx + kLegendRowPx / 2;
    for (const auto& k : rows[r]) {
      DrawKeySwatch(img, {x + 12, y}, k);
      figure::PutText(img, k.label, {x + 30, y + 5}, kTickScale);
      x += 32 + TextWidth(k.label, kTickScale) + 18;
    }
  }
}

std::string TickText(const Axis& a, double t) {
  if (!a.log) return figure::FormatTick(t, a.ticks.step);
  // 10^t for whole t: "0.01", "1", "1000"; "1e+06" beyond.
  return FormatNumber(std::pow(10.0, t), 6);
}

// Horizontal grid lines, y ticks with labels and the rotated y label.
void DrawYAxis(cv::Mat& img, const PlotArea& p, const Axis& y, const std::string& label) {
  for (double t : y.ticks.values) {
    const double value = y.log ? std::pow(10.0, t) : t;
    const int v = static_cast<int>(std::lround(p.YToPixel(value)));
    cv::line(img, {p.rect.x, v}, {p.rect.x + p.rect.width - 1, v}, figure::kGridLine, 1);
    cv::line(img, {p.rect.x - 5, v}, {p.rect.x, v}, figure::kBlack, 1);
    const std::string s = TickText(y, t);
    figure::PutText(img, s, {p.rect.x - 8 - TextWidth(s, kTickScale), v + 5}, kTickScale);
  }
  PutVerticalText(img, label, {14, p.rect.y + p.rect.height / 2}, 0.5);
}

// Vertical grid lines and x ticks with labels.
void DrawXAxis(cv::Mat& img, const PlotArea& p, const Axis& x) {
  const int bottom = p.rect.y + p.rect.height - 1;
  for (double t : x.ticks.values) {
    const int u = static_cast<int>(std::lround(p.XToPixel(t)));
    cv::line(img, {u, p.rect.y}, {u, bottom}, figure::kGridLine, 1);
    cv::line(img, {u, bottom}, {u, bottom + 5}, figure::kBlack, 1);
    const std::string s = figure::FormatTick(t, x.ticks.step);
    figure::PutText(img, s, {u - TextWidth(s, kTickScale) / 2, bottom + 20}, kTickScale);
  }
}

void DrawXLabel(cv::Mat& img, const PlotArea& p, const std::string& label) {
  const int y = p.rect.y + p.rect.height + kTickLabelPx + 18;
  figure::PutText(img, label, {p.rect.x + (p.rect.width - TextWidth(label, 0.5)) / 2, y}, 0.5);
}

// The title from the plot's left edge, shrunk (down to scale 0.42) and then
// cut with "..." to fit the image.
void DrawTitle(cv::Mat& img, const std::string& title) {
  const int room = img.cols - kLeftPx - 8;
  double scale = 0.6;
  while (scale > 0.43 && TextWidth(title, scale) > room) scale -= 0.02;
  std::string t = title;
  while (t.size() > 4 && TextWidth(t, scale) > room) t = t.substr(0, t.size() - 4) + "...";
  figure::PutText(img, t, {kLeftPx, 24}, scale, 1);
}

void DrawBounds(cv::Mat& img, const PlotArea& p, const std::vector<BoundLine>& bounds) {
  for (const auto& b : bounds) {
    const double v = p.YToPixel(b.value);
    if (!Finite(v)) continue;
    figure::DrawPolyline(img,
                         {{static_cast<double>(p.rect.x), v}, {p.rect.x + p.rect.width - 1.0, v}},
                         kBound, 2, true);
  }
}

// Labels for variants: the names when each fits `max_px`, else "v1", "v2", ...
// with a key. Returns whether the key is needed.
bool VariantLabels(const std::vector<std::string>& names, int max_px,
                   std::vector<std::string>* labels) {
  bool fit = true;
  for (const auto& n : names) fit = fit && TextWidth(n, kTickScale) <= max_px;
  labels->clear();
  for (size_t i = 0; i < names.size(); ++i)
    labels->push_back(fit ? names[i] : fmt::format("v{}", i + 1));
  return !fit;
}

// The key of numbered variants: one "vN  name" per row.
void DrawVariantKey(cv::Mat& img, const std::vector<std::string>& names, int top) {
  for (size_t i = 0; i < names.size(); ++i) {
    figure::PutText(img, fmt::format("v{} = {}", i + 1, names[i]),
                    {kLeftPx, top + 14 + static_cast<int>(i) * kKeyRowPx}, kTickScale);
  }
}

// The deterministic jitter of the i-th point in [-0.5, 0.5) (golden-ratio sequence).
double Jitter(size_t i) {
  const double g = std::fmod(0.5 + static_cast<double>(i) * 0.6180339887498949, 1.0);
  return g - 0.5;
}

std::vector<double> FiniteOnly(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v) {
    if (Finite(x)) out.push_back(x);
  }
  return out;
}

// A metric or scenario name as a file-name part: [A-Za-z0-9._-], others '_'.
std::string FilePart(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out.empty() ? "_" : out;
}

std::string BoundText(const std::string& statistic, const char* op, double v) {
  return fmt::format("{} {} {}", statistic, op, FormatNumber(v, 4));
}

double TrialRtf(const TrialResult& r) {
  auto it = r.timing.find("real_time_factor");
  if (it != r.timing.end()) return it->second;
  it = r.metrics.find("real_time_factor");
  return it != r.metrics.end() ? it->second : kNaN;
}

}  // namespace

double PlotArea::XToPixel(double x) const {
  return rect.x + (x - x_lo) / (x_hi - x_lo) * (rect.width - 1);
}

double PlotArea::YToPixel(double y) const {
  double v = y;
  if (log_y) v = y > 0.0 ? std::log10(y) : kNaN;
  return rect.y + rect.height - 1 - (v - y_lo) / (y_hi - y_lo) * (rect.height - 1);
}

BoxStats ComputeBoxStats(const std::vector<double>& values) {
  std::vector<double> v = FiniteOnly(values);
  std::sort(v.begin(), v.end());
  BoxStats b;
  b.n = static_cast<int>(v.size());
  if (v.empty()) {
    b.q1 = b.median = b.q3 = b.whisker_lo = b.whisker_hi = b.min = b.max = kNaN;
    return b;
  }
  b.q1 = stats::QuantileOfSorted(v, 0.25);
  b.median = stats::QuantileOfSorted(v, 0.5);
  b.q3 = stats::QuantileOfSorted(v, 0.75);
  b.min = v.front(), b.max = v.back();
  const double iqr = b.q3 - b.q1;
  const double lo_fence = b.q1 - 1.5 * iqr, hi_fence = b.q3 + 1.5 * iqr;
  b.whisker_lo = b.q1, b.whisker_hi = b.q3;
  for (double x : v) {
    if (x >= lo_fence) b.whisker_lo = std::min(b.whisker_lo, x);
    if (x <= hi_fence) b.whisker_hi = std::max(b.whisker_hi, x);
  }
  return b;
}

cv::Mat DrawBoxPlot(const BoxPlotInput& in, PlotArea* area) {
  const size_t n = std::min(in.names.size(), in.values.size());
  std::vector<BoxStats> boxes;
  Range yr;
  for (size_t i = 0; i < n; ++i) {
    boxes.push_back(ComputeBoxStats(in.values[i]));
    for (double v : in.values[i]) yr.Add(v);
  }
  if (yr.Empty()) return {};
  for (const auto& b : in.bounds) yr.Add(b.value);

  const int width = std::max(400, in.size_px.width);
  const int plot_w = width - kLeftPx - kRightPx;
  const double slot = static_cast<double>(plot_w) / static_cast<double>(n);
  std::vector<std::string> labels;
  const bool keyed = VariantLabels(in.names, static_cast<int>(slot) - 6, &labels);

  std::vector<Key> keys = {{Key::Kind::kDot, kPoints, "trial"},
                           {Key::Kind::kBox, kBoxEdge, "p25-p75"},
                           {Key::Kind::kLine, kMedian, "median"},
                           {Key::Kind::kLine, kBoxEdge, "whiskers: 1.5 IQR"}};
  for (const auto& b : in.bounds) keys.push_back({Key::Kind::kDashed, kBound, "gate " + b.label});
  const auto key_rows = KeyRows(keys, width - kLeftPx - kRightPx);
  const int top = kTitlePx + static_cast<int>(key_rows.size()) * kLegendRowPx + 10;
  const int key_h = keyed ? static_cast<int>(n) * kKeyRowPx + 10 : 0;
  const int height = std::max(300, in.size_px.height) + key_h;
  const int plot_h = height - key_h - top - kTickLabelPx - kXLabelPx;

  cv::Mat img(height, width, CV_8UC3, figure::kWhite);
  Axis x;
  x.lo = -0.5, x.hi = static_cast<double>(n) - 0.5;
  const Axis y = LinearAxis(yr, 0.05);
  const PlotArea p = MakeArea(cv::Rect(kLeftPx, top, plot_w, plot_h), x, y);

  DrawTitle(img, in.title);
  DrawKeys(img, key_rows, kLeftPx, kTitlePx);
  DrawYAxis(img, p, y, in.y_label);
  const double half = std::min(40.0, slot * 0.3);
  const int bottom = p.rect.y + p.rect.height - 1;
  for (size_t i = 0; i < n; ++i) {
    const double cx = p.XToPixel(static_cast<double>(i));
    const std::string& s = labels[i];
    figure::PutText(img, s,
                    {static_cast<int>(std::lround(cx)) - TextWidth(s, kTickScale) / 2, bottom + 20},
                    kTickScale);
    cv::line(img, {static_cast<int>(std::lround(cx)), bottom},
             {static_cast<int>(std::lround(cx)), bottom + 5}, figure::kBlack, 1);
    const BoxStats& b = boxes[i];
    if (b.n == 0) {
      figure::PutText(img, "no data",
                      {static_cast<int>(std::lround(cx)) - TextWidth("no data", kTickScale) / 2,
                       p.rect.y + p.rect.height / 2},
                      kTickScale);
      continue;
    }
    const double y1 = p.YToPixel(b.q1), y3 = p.YToPixel(b.q3);
    const double ylo = p.YToPixel(b.whisker_lo), yhi = p.YToPixel(b.whisker_hi);
    // Whiskers and caps.
    figure::DrawPolyline(img, {{cx, y1}, {cx, ylo}}, kBoxEdge, 1, false);
    figure::DrawPolyline(img, {{cx, y3}, {cx, yhi}}, kBoxEdge, 1, false);
    figure::DrawPolyline(img, {{cx - half / 2, ylo}, {cx + half / 2, ylo}}, kBoxEdge, 1, false);
    figure::DrawPolyline(img, {{cx - half / 2, yhi}, {cx + half / 2, yhi}}, kBoxEdge, 1, false);
    // The box.
    const std::vector<cv::Point> box = {
        figure::Fixed({cx - half, y3}), figure::Fixed({cx + half, y3}),
        figure::Fixed({cx + half, y1}), figure::Fixed({cx - half, y1})};
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{box}, kBoxFill, cv::LINE_AA,
                 figure::kShift);
    cv::polylines(img, std::vector<std::vector<cv::Point>>{box}, true, kBoxEdge, 1, cv::LINE_AA,
                  figure::kShift);
    // The trials, jittered across the box.
    size_t k = 0;
    for (double v : in.values[i]) {
      if (!Finite(v)) continue;
      const cv::Point2d c(cx + Jitter(k++) * 1.4 * half, p.YToPixel(v));
      cv::circle(img, figure::Fixed(c), 3 << figure::kShift, kPoints, cv::FILLED, cv::LINE_AA,
                 figure::kShift);
    }
    const double ym = p.YToPixel(b.median);
    figure::DrawPolyline(img, {{cx - half, ym}, {cx + half, ym}}, kMedian, 2, false);
  }
  DrawBounds(img, p, in.bounds);
  cv::rectangle(img, p.rect, figure::kBlack, 1);
  if (keyed) DrawVariantKey(img, in.names, height - key_h);
  if (area) *area = p;
  return img;
}

cv::Mat DrawAneesFigure(const AneesFigureInput& in, PlotArea* area) {
  Range all, positive;
  for (double v : in.anees) {
    all.Add(v);
    if (v > 0.0) positive.Add(v);
  }
  if (all.Empty()) return {};
  const std::vector<double> refs = {in.bounds.lo, in.bounds.hi, 3.0};
  for (double r : refs) all.Add(r);
  for (double r : refs) {
    if (r > 0.0) positive.Add(r);
  }
  const bool log = !positive.Empty() && all.lo > 0.0 && positive.hi / positive.lo > 30.0;

  const int width = std::max(400, in.size_px.width), height = std::max(300, in.size_px.height);
  std::vector<Key> keys = {
      {Key::Kind::kLine, kAnees, fmt::format("ANEES (pose, mean of {} runs)", in.runs)},
      {Key::Kind::kDashed, kChi2,
       fmt::format("95 % bounds [{}, {}]", FormatNumber(in.bounds.lo, 3),
                   FormatNumber(in.bounds.hi, 3))},
      {Key::Kind::kLine, kReference, "3 (consistent)"}};
  const auto key_rows = KeyRows(keys, width - kLeftPx - kRightPx);
  const int top = kTitlePx + static_cast<int>(key_rows.size()) * kLegendRowPx + 10;
  const cv::Rect rect(kLeftPx, top, width - kLeftPx - kRightPx,
                      height - top - kTickLabelPx - kXLabelPx);

  Range xr;
  xr.Add(0.0), xr.Add(std::max<double>(1.0, static_cast<double>(in.anees.size()) - 1.0));
  Axis x = LinearAxis(xr, 0.0);
  x.lo = 0.0;
  const Axis y = log ? LogAxis(positive.lo, positive.hi) : LinearAxis(all, 0.05);
  const PlotArea p = MakeArea(rect, x, y);

  cv::Mat img(height, width, CV_8UC3, figure::kWhite);
  DrawTitle(img, in.title);
  DrawKeys(img, key_rows, kLeftPx, kTitlePx);
  DrawXAxis(img, p, x);
  DrawYAxis(img, p, y, log ? "ANEES (log scale)" : "ANEES");
  DrawXLabel(img, p, "tick index (ticks at the scenario's drive.tick_hz)");
  const auto hline = [&](double v, const cv::Scalar& c, bool dashed) {
    const double py = p.YToPixel(v);
    if (Finite(py))
      figure::DrawPolyline(
          img, {{static_cast<double>(rect.x), py}, {rect.x + rect.width - 1.0, py}}, c, 2, dashed);
  };
  hline(3.0, kReference, false);
  hline(in.bounds.lo, kChi2, true);
  hline(in.bounds.hi, kChi2, true);
  std::vector<cv::Point2d> pts;
  for (size_t k = 0; k < in.anees.size(); ++k) {
    const double v = in.anees[k];
    pts.push_back(Finite(v) && (!log || v > 0.0) ? Px(p, static_cast<double>(k), v)
                                                 : cv::Point2d(kNaN, kNaN));
  }
  figure::DrawPolyline(img, pts, kAnees, 1, false);
  cv::rectangle(img, rect, figure::kBlack, 1);
  if (area) *area = p;
  return img;
}

cv::Mat DrawGridFigure(const GridFigureInput& in, PlotArea* area) {
  const size_t n = std::min(in.x.size(), in.median.size());
  Range xr, yr;
  bool any = false;
  for (size_t i = 0; i < n; ++i) {
    if (!Finite(in.x[i]) || !Finite(in.median[i])) continue;
    any = true;
    xr.Add(in.x[i]);
    yr.Add(in.median[i]);
    if (i < in.median_ci.size()) yr.Add(in.median_ci[i].lo), yr.Add(in.median_ci[i].hi);
  }
  if (!any) return {};
  for (const auto& b : in.bounds) yr.Add(b.value);

  const int width = std::max(400, in.size_px.width), height = std::max(300, in.size_px.height);
  std::vector<Key> keys = {{Key::Kind::kBigDot, kAnees, "median"},
                           {Key::Kind::kLine, kBoxEdge, "bootstrap 95 % interval"}};
  for (const auto& b : in.bounds) keys.push_back({Key::Kind::kDashed, kBound, "gate " + b.label});
  const auto key_rows = KeyRows(keys, width - kLeftPx - kRightPx);
  const int top = kTitlePx + static_cast<int>(key_rows.size()) * kLegendRowPx + 10;
  const cv::Rect rect(kLeftPx, top, width - kLeftPx - kRightPx,
                      height - top - kTickLabelPx - kXLabelPx);
  // x: the grid values with a margin of 8 % either side.
  double span = xr.hi - xr.lo;
  if (!(span > 0.0)) span = std::max(1.0, std::abs(xr.hi));
  Range xpad;
  xpad.Add(xr.lo - 0.08 * span), xpad.Add(xr.hi + 0.08 * span);
  Axis x = LinearAxis(xpad, 0.0, false);
  const Axis y = LinearAxis(yr, 0.05);
  const PlotArea p = MakeArea(rect, x, y);

  cv::Mat img(height, width, CV_8UC3, figure::kWhite);
  DrawTitle(img, in.title);
  DrawKeys(img, key_rows, kLeftPx, kTitlePx);
  DrawXAxis(img, p, x);
  DrawYAxis(img, p, y, in.y_label);
  DrawXLabel(img, p, in.x_label);
  DrawBounds(img, p, in.bounds);
  std::vector<std::pair<double, double>> line;
  for (size_t i = 0; i < n; ++i) {
    if (Finite(in.x[i]) && Finite(in.median[i])) line.emplace_back(in.x[i], in.median[i]);
  }
  std::sort(line.begin(), line.end());
  std::vector<cv::Point2d> pts;
  for (const auto& [xv, yv] : line) pts.push_back(Px(p, xv, yv));
  figure::DrawPolyline(img, pts, kAnees, 1, false);
  for (size_t i = 0; i < n; ++i) {
    if (!Finite(in.x[i]) || !Finite(in.median[i])) continue;
    const double cx = p.XToPixel(in.x[i]);
    if (i < in.median_ci.size() && Finite(in.median_ci[i].lo) && Finite(in.median_ci[i].hi)) {
      const double lo = p.YToPixel(in.median_ci[i].lo), hi = p.YToPixel(in.median_ci[i].hi);
      figure::DrawPolyline(img, {{cx, lo}, {cx, hi}}, kBoxEdge, 2, false);
      figure::DrawPolyline(img, {{cx - 8, lo}, {cx + 8, lo}}, kBoxEdge, 2, false);
      figure::DrawPolyline(img, {{cx - 8, hi}, {cx + 8, hi}}, kBoxEdge, 2, false);
    }
    cv::circle(img, figure::Fixed(Px(p, in.x[i], in.median[i])), 5 << figure::kShift, kAnees,
               cv::FILLED, cv::LINE_AA, figure::kShift);
  }
  cv::rectangle(img, rect, figure::kBlack, 1);
  if (area) *area = p;
  return img;
}

std::vector<int> ParetoFront(const std::vector<ParetoPoint>& points) {
  std::vector<int> front;
  for (size_t i = 0; i < points.size(); ++i) {
    const auto& a = points[i];
    if (!Finite(a.x) || !Finite(a.y)) continue;
    bool dominated = false;
    for (size_t j = 0; j < points.size() && !dominated; ++j) {
      const auto& b = points[j];
      if (j == i || !Finite(b.x) || !Finite(b.y)) continue;
      dominated = b.x >= a.x && b.y <= a.y && (b.x > a.x || b.y < a.y);
    }
    if (!dominated) front.push_back(static_cast<int>(i));
  }
  std::stable_sort(front.begin(), front.end(),
                   [&](int a, int b) { return points[a].x < points[b].x; });
  return front;
}

cv::Mat DrawParetoFigure(const ParetoFigureInput& in, PlotArea* area) {
  Range xr, yr;
  for (const auto& q : in.points) {
    if (Finite(q.x) && Finite(q.y)) xr.Add(q.x), yr.Add(q.y);
  }
  if (xr.Empty()) return {};
  const std::vector<int> front = ParetoFront(in.points);
  const std::set<int> on_front(front.begin(), front.end());

  const int width = std::max(400, in.size_px.width);
  std::vector<std::string> names, labels;
  for (const auto& q : in.points) names.push_back(q.label);
  const bool keyed = VariantLabels(names, 200, &labels);
  const int key_h = keyed ? static_cast<int>(names.size()) * kKeyRowPx + 10 : 0;
  const int height = std::max(300, in.size_px.height) + key_h;
  std::vector<Key> keys = {{Key::Kind::kBigDot, kParetoOther, "variant (medians over its trials)"},
                           {Key::Kind::kBigDot, kParetoFront, "Pareto-optimal (joined)"}};
  const auto key_rows = KeyRows(keys, width - kLeftPx - kRightPx);
  const int top = kTitlePx + static_cast<int>(key_rows.size()) * kLegendRowPx + 10;
  const cv::Rect rect(kLeftPx, top, width - kLeftPx - kRightPx,
                      height - key_h - top - kTickLabelPx - kXLabelPx);
  Range xpad = xr;
  const double span = xr.hi - xr.lo > 0.0 ? xr.hi - xr.lo : std::max(0.1, std::abs(xr.hi) * 0.2);
  xpad.Add(xr.lo - 0.1 * span), xpad.Add(xr.hi + 0.25 * span);  // room for labels on the right
  const Axis x = LinearAxis(xpad, 0.0, xr.lo >= 0.0);
  const Axis y = LinearAxis(yr, 0.1);
  const PlotArea p = MakeArea(rect, x, y);

  cv::Mat img(height, width, CV_8UC3, figure::kWhite);
  DrawTitle(img, in.title);
  DrawKeys(img, key_rows, kLeftPx, kTitlePx);
  DrawXAxis(img, p, x);
  DrawYAxis(img, p, y, in.y_label);
  DrawXLabel(img, p, in.x_label);
  std::vector<cv::Point2d> line;
  for (int i : front) line.push_back(Px(p, in.points[i].x, in.points[i].y));
  figure::DrawPolyline(img, line, kParetoFront, 2, false);
  for (size_t i = 0; i < in.points.size(); ++i) {
    const auto& q = in.points[i];
    if (!Finite(q.x) || !Finite(q.y)) continue;
    const bool f = on_front.count(static_cast<int>(i)) > 0;
    const cv::Point2d c = Px(p, q.x, q.y);
    cv::circle(img, figure::Fixed(c), (f ? 7 : 5) << figure::kShift,
               f ? kParetoFront : kParetoOther, cv::FILLED, cv::LINE_AA, figure::kShift);
    figure::PutHaloText(
        img, labels[i],
        {static_cast<int>(std::lround(c.x)) + 10, static_cast<int>(std::lround(c.y)) - 8},
        kTickScale);
  }
  cv::rectangle(img, rect, figure::kBlack, 1);
  if (keyed) DrawVariantKey(img, names, height - key_h);
  if (area) *area = p;
  return img;
}

std::vector<std::string> SweepFigureMetrics(const SweepPlan& plan) {
  std::vector<std::string> out;
  for (const auto& g : plan.gates) {
    if (g.metric == "pass_rate" || g.metric == "anees_pose") continue;
    if (std::find(out.begin(), out.end(), g.metric) == out.end()) out.push_back(g.metric);
  }
  if (out.empty()) out.push_back("final_position_error_m");
  return out;
}

std::optional<std::vector<double>> SingleNumericGridAxis(const SweepPlan& plan, std::string* key) {
  if (plan.variants.empty()) return std::nullopt;
  std::vector<double> values;
  const std::string k = plan.variants.front().overrides.empty()
                            ? std::string()
                            : plan.variants.front().overrides[0].dotted_key;
  for (const auto& v : plan.variants) {
    if (v.overrides.size() != 1 || v.overrides[0].dotted_key != k) return std::nullopt;
    const std::string& s = v.overrides[0].value;
    double d = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
    if (ec != std::errc() || end != s.data() + s.size() || !Finite(d)) return std::nullopt;
    values.push_back(d);
  }
  if (key) *key = k;
  return values;
}

std::vector<std::vector<double>> TrialValuesByVariant(const SweepPlan& plan,
                                                      const std::vector<TrialResult>& results,
                                                      const std::string& metric) {
  std::vector<std::vector<double>> values(plan.variants.size());
  for (const auto& r : results) {
    if (!r.has_report || !r.trial || r.trial->variant < 0 ||
        r.trial->variant >= static_cast<int>(values.size()))
      continue;
    const auto it = r.metrics.find(metric);
    if (it != r.metrics.end() && Finite(it->second)) values[r.trial->variant].push_back(it->second);
  }
  return values;
}

std::vector<std::string> WriteSweepFigures(const OutputDir& out, const SweepPlan& plan,
                                           const std::vector<TrialResult>& results,
                                           const std::vector<VariantSummary>& variants) {
  std::vector<std::string> written;
  const auto write = [&](const std::string& name, const cv::Mat& img) {
    if (img.empty()) return;
    out.WriteImage(name, img);
    written.push_back(name);
  };
  std::vector<std::string> names;
  for (const auto& v : plan.variants) names.push_back(v.name);
  const std::vector<std::string> metrics = SweepFigureMetrics(plan);

  // Box plots of the trial values.
  for (const auto& m : metrics) {
    BoxPlotInput in;
    in.y_label = m;
    in.names = names;
    in.values = TrialValuesByVariant(plan, results, m);
    for (const auto& g : plan.gates) {
      if (g.metric != m) continue;
      if (g.min) in.bounds.push_back({*g.min, BoundText(g.statistic, ">=", *g.min)});
      if (g.max) in.bounds.push_back({*g.max, BoundText(g.statistic, "<=", *g.max)});
    }
    in.title = fmt::format("{} per variant, over its trials", m);
    write("figures/box_" + FilePart(m) + ".png", DrawBoxPlot(in));
  }

  // The metric's median against the single numeric grid axis.
  std::string key;
  if (const auto xs = SingleNumericGridAxis(plan, &key); xs && variants.size() == xs->size()) {
    for (const auto& m : metrics) {
      GridFigureInput in;
      in.x = *xs;
      in.x_label = key;
      in.y_label = m;
      in.title = fmt::format("median {} against {}", m, key);
      for (const auto& v : variants) {
        const auto it = v.metrics.find(m);
        in.median.push_back(it != v.metrics.end() ? it->second.summary.median : kNaN);
        in.median_ci.push_back(it != v.metrics.end() ? it->second.median_ci : stats::Interval{});
      }
      for (const auto& g : plan.gates) {
        if (g.metric != m || g.statistic != "median") continue;
        if (g.min) in.bounds.push_back({*g.min, BoundText(g.statistic, ">=", *g.min)});
        if (g.max) in.bounds.push_back({*g.max, BoundText(g.statistic, "<=", *g.max)});
      }
      write("figures/grid_" + FilePart(m) + ".png", DrawGridFigure(in));
    }
  }

  // Accuracy against speed.
  {
    std::string accuracy = "final_position_error_m";
    const auto has_median = [&](const std::string& m) {
      return std::any_of(variants.begin(), variants.end(), [&](const VariantSummary& v) {
        const auto it = v.metrics.find(m);
        return it != v.metrics.end() && Finite(it->second.summary.median);
      });
    };
    if (!has_median(accuracy)) accuracy = "ate_rmse_m";
    ParetoFigureInput in;
    in.x_label = "median real-time factor (simulated s / wall s; higher is faster)";
    in.y_label = "median " + accuracy;
    in.title =
        fmt::format("accuracy against speed: median {} and real-time factor per variant", accuracy);
    std::vector<std::vector<double>> rtf(variants.size());
    for (const auto& r : results) {
      if (r.has_report && r.trial && r.trial->variant >= 0 &&
          r.trial->variant < static_cast<int>(rtf.size()))
        rtf[r.trial->variant].push_back(TrialRtf(r));
    }
    for (size_t v = 0; v < variants.size(); ++v) {
      const auto it = variants[v].metrics.find(accuracy);
      in.points.push_back({variants[v].name, stats::Median(FiniteOnly(rtf[v])),
                           it != variants[v].metrics.end() ? it->second.summary.median : kNaN});
    }
    write("figures/pareto.png", DrawParetoFigure(in));
  }

  // Monte-Carlo ANEES per variant and scenario.
  for (size_t v = 0; v < variants.size(); ++v) {
    for (const auto& a : variants[v].anees) {
      AneesFigureInput in;
      in.anees = a.anees;
      in.bounds = a.bounds;
      in.runs = a.runs;
      in.title = fmt::format("ANEES of {} on {} (time average {}, {})", variants[v].name,
                             a.scenario, FormatNumber(a.anees_mean, 3),
                             a.within() ? "within bounds" : "OUTSIDE bounds");
      write(fmt::format("figures/anees_{}_{}.png", v, FilePart(a.scenario)), DrawAneesFigure(in));
    }
  }
  return written;
}

}  // namespace salsa::harness
