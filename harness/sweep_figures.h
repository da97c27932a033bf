// The PNG figures of a sweep (`salsa sweep merge` writes them under figures/),
// drawn like the run's figures (harness/figures/figure_style.h: palette,
// ticks, Hershey text, LINE_AA) and deterministic: the same summaries give the
// same pixels.
//
//   figures/box_<metric>.png   per gated metric (final_position_error_m when no
//                              metric is gated): a box per variant over its
//                              trials' finite values — median, quartiles (type-7
//                              p25/p75), Tukey whiskers (furthest value within
//                              1.5 IQR of the box), every value as a dot
//                              jittered deterministically — and each gate's
//                              bound on that metric as a dashed line
//   figures/anees_<v>_<scenario>.png   Monte-Carlo ANEES per tick of variant v
//                              on a scenario, with its 95 % bounds (dashed) and
//                              3 (the expected value for 3 dof); log y when the
//                              values span more than a factor of 30
//   figures/grid_<metric>.png  when the plan has exactly one grid axis and its
//                              values are numbers: the metric's median with its
//                              bootstrap 95 % interval against the grid value
//                              (the gated metrics, or final_position_error_m)
//   figures/pareto.png         median final_position_error_m (ate_rmse_m when
//                              there is none) against median real-time factor,
//                              one labelled point per variant, the
//                              Pareto-optimal ones (no variant both faster
//                              and more accurate) highlighted and joined
// Every figure but pareto.png is a pure function of the summaries and the
// trials' metrics; pareto.png shows wall-clock timing, which differs between
// two runs of a sweep. A figure without a finite value to show is not written. Variant names longer
// than fit under a box are replaced by their number ("v1", "v2", ...) and a key
// lists the names.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "harness/output_dir.h"
#include "harness/stats/interval.h"
#include "harness/sweep_plan.h"
#include "harness/sweep_results.h"
#include "harness/sweep_summary.h"

namespace salsa::harness {

// Where a figure's plot area lies and how data map to its pixels (pixel
// centres at integers; y grows downward). Returned by the Draw functions so a
// test can check that a mark is where its value maps.
struct PlotArea {
  cv::Rect rect;
  double x_lo = 0.0, x_hi = 1.0;
  double y_lo = 0.0, y_hi = 1.0;  // log_y: the range of log10(y)
  bool log_y = false;
  double XToPixel(double x) const;
  double YToPixel(double y) const;  // NaN for y <= 0 on a log axis
};

// A horizontal reference line across a plot (a gate's bound, a chi-square bound).
struct BoundLine {
  double value = 0.0;
  std::string label;  // "median <= 0.2"
};

// The five numbers a box shows, over the finite values (NaN fields when none).
struct BoxStats {
  int n = 0;
  double q1 = 0.0, median = 0.0, q3 = 0.0;    // type-7 quantiles 0.25, 0.5, 0.75
  double whisker_lo = 0.0, whisker_hi = 0.0;  // furthest values within 1.5 IQR of the box
  double min = 0.0, max = 0.0;
};
BoxStats ComputeBoxStats(const std::vector<double>& values);

struct BoxPlotInput {
  std::string title;
  std::string y_label;                      // the metric's name (carries its unit)
  std::vector<std::string> names;           // one per box (variant)
  std::vector<std::vector<double>> values;  // per box; non-finite values are ignored
  std::vector<BoundLine> bounds;            // dashed
  cv::Size size_px{900, 560};
};
// An empty Mat when no box has a finite value.
cv::Mat DrawBoxPlot(const BoxPlotInput& in, PlotArea* area = nullptr);

// A box plot's values: per plan variant, the finite values of `metric` in the
// reports of its trials.
std::vector<std::vector<double>> TrialValuesByVariant(const SweepPlan& plan,
                                                      const std::vector<TrialResult>& results,
                                                      const std::string& metric);

struct AneesFigureInput {
  std::string title;
  std::vector<double> anees;  // per tick; non-finite values break the line
  stats::Interval bounds;     // 95 % bounds of the ANEES (dashed)
  int runs = 0;               // runs averaged, for the legend
  cv::Size size_px{900, 480};
};
// An empty Mat when no value is finite.
cv::Mat DrawAneesFigure(const AneesFigureInput& in, PlotArea* area = nullptr);

struct GridFigureInput {
  std::string title;
  std::string x_label;                     // the grid key
  std::string y_label;                     // the metric
  std::vector<double> x;                   // the grid values
  std::vector<double> median;              // per x
  std::vector<stats::Interval> median_ci;  // per x; NaN ends draw no bar
  std::vector<BoundLine> bounds;           // gates on the median (dashed)
  cv::Size size_px{900, 520};
};
// An empty Mat when no median is finite.
cv::Mat DrawGridFigure(const GridFigureInput& in, PlotArea* area = nullptr);

struct ParetoPoint {
  std::string label;
  double x = 0.0;  // real-time factor: higher is better
  double y = 0.0;  // error: lower is better
};
// Indices of the points no other point dominates (x >= and y <= with one
// strict), non-finite points left out, sorted by x ascending (ties by index).
std::vector<int> ParetoFront(const std::vector<ParetoPoint>& points);

struct ParetoFigureInput {
  std::string title;
  std::string x_label, y_label;
  std::vector<ParetoPoint> points;
  cv::Size size_px{900, 600};
};
// An empty Mat when no point is finite.
cv::Mat DrawParetoFigure(const ParetoFigureInput& in, PlotArea* area = nullptr);

// The metrics the box and grid figures show: the gated metrics in gate order
// (not pass_rate, not anees_pose), or final_position_error_m when none is.
std::vector<std::string> SweepFigureMetrics(const SweepPlan& plan);

// The numeric values of the plan's single grid axis, one per variant, when
// it has exactly one axis and each value is a number; nullopt otherwise.
// `key` receives the axis key.
std::optional<std::vector<double>> SingleNumericGridAxis(const SweepPlan& plan,
                                                         std::string* key = nullptr);

// Writes every figure above that has data under out/figures/ and returns
// their paths relative to out ("figures/box_ate_rmse_m.png", ...), in the
// order box, grid, pareto, anees. Throws EnvironmentError when a file cannot
// be written.
std::vector<std::string> WriteSweepFigures(const OutputDir& out, const SweepPlan& plan,
                                           const std::vector<TrialResult>& results,
                                           const std::vector<VariantSummary>& variants);

}  // namespace salsa::harness
