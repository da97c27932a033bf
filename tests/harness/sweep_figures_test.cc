#include "harness/sweep_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "harness/figures/figure_style.h"
#include "harness/sweep_summary.h"
#include "tests/harness/cli_test_util.h"

namespace salsa::harness {
namespace {

bool Near(const cv::Vec3b& px, const cv::Scalar& c, int tol = 40) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(px[k] - static_cast<int>(c[k])) > tol) return false;
  }
  return true;
}

// Pixels Near `colour` in row y between x0 and x1 (inclusive).
int CountInRow(const cv::Mat& img, int y, int x0, int x1, const cv::Scalar& colour, int tol = 40) {
  int n = 0;
  for (int x = std::max(0, x0); x <= std::min(img.cols - 1, x1); ++x)
    n += Near(img.at<cv::Vec3b>(y, x), colour, tol);
  return n;
}

// Pixels Near `colour` in column x between y0 and y1 (inclusive).
int CountInColumn(const cv::Mat& img, int x, int y0, int y1, const cv::Scalar& colour,
                  int tol = 40) {
  int n = 0;
  for (int y = std::max(0, y0); y <= std::min(img.rows - 1, y1); ++y)
    n += Near(img.at<cv::Vec3b>(y, x), colour, tol);
  return n;
}

int Distinct(const cv::Mat& img) {
  std::set<int> colours;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const auto p = img.at<cv::Vec3b>(y, x);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  return static_cast<int>(colours.size());
}

int Round(double v) {
  return static_cast<int>(std::lround(v));
}

const cv::Scalar kRed = figure::kEstimate;
const cv::Scalar kBlue{200, 90, 20};
const cv::Scalar kGrey = figure::kDeadReckoning;

BoxPlotInput TwoBoxes() {
  BoxPlotInput in;
  in.title = "ate_rmse_m per variant";
  in.y_label = "ate_rmse_m";
  in.names = {"a=1", "a=2"};
  in.values = {{0.10, 0.20, 0.30, 0.40, 0.50}, {0.60, 0.70, 0.80, 0.90, 1.00, std::nan("")}};
  in.bounds = {{0.45, "median <= 0.45"}};
  return in;
}

TEST(SweepBoxStats, QuartilesAreType7AndWhiskersStopAtOneAndAHalfIqr) {
  const BoxStats b = ComputeBoxStats({4.0, 1.0, 3.0, 100.0, 2.0, std::nan(""), INFINITY});
  EXPECT_EQ(b.n, 5);
  EXPECT_DOUBLE_EQ(b.q1, 2.0);
  EXPECT_DOUBLE_EQ(b.median, 3.0);
  EXPECT_DOUBLE_EQ(b.q3, 4.0);
  EXPECT_DOUBLE_EQ(b.whisker_lo, 1.0);
  EXPECT_DOUBLE_EQ(b.whisker_hi, 4.0) << "100 lies beyond q3 + 1.5 IQR = 7";
  EXPECT_DOUBLE_EQ(b.max, 100.0);
  EXPECT_EQ(ComputeBoxStats({}).n, 0);
  EXPECT_TRUE(std::isnan(ComputeBoxStats({std::nan("")}).median));
}

TEST(SweepBoxPlot, HasTheRequestedSizeAndIsNotBlank) {
  PlotArea area;
  const cv::Mat img = DrawBoxPlot(TwoBoxes(), &area);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.size(), cv::Size(900, 560));
  EXPECT_GT(Distinct(img), 20);
  EXPECT_TRUE(cv::Rect(0, 0, img.cols, img.rows).contains(area.rect.tl()));
  EXPECT_TRUE(cv::Rect(0, 0, img.cols + 1, img.rows + 1).contains(area.rect.br()));
}

TEST(SweepBoxPlot, MedianLineLiesAtTheMedianMappedThroughTheAxis) {
  PlotArea area;
  const cv::Mat img = DrawBoxPlot(TwoBoxes(), &area);
  for (int v = 0; v < 2; ++v) {
    const int cx = Round(area.XToPixel(v));
    const double median = v == 0 ? 0.30 : 0.80;
    const int row = Round(area.YToPixel(median));
    int best = -1, best_count = 0;
    for (int y = row - 6; y <= row + 6; ++y) {
      const int n = CountInRow(img, y, cx - 30, cx + 30, figure::kBlack, 60);
      if (n > best_count) best = y, best_count = n;
    }
    EXPECT_NEAR(best, row, 1) << "variant " << v;
    EXPECT_GE(best_count, 40) << "a median line ~2 x 40 px wide";
    // The box (light fill) between the median and the upper quartile.
    const double q3 = v == 0 ? 0.40 : 0.90;
    const int mid = Round(area.YToPixel((median + q3) / 2));
    EXPECT_GT(CountInRow(img, mid, cx - 35, cx + 35, cv::Scalar(245, 226, 200), 12), 30);
    // Nothing of the box far above the whisker's end.
    const int above = Round(area.YToPixel((v == 0 ? 0.50 : 1.00))) - 12;
    EXPECT_EQ(CountInRow(img, above, cx - 35, cx + 35, cv::Scalar(245, 226, 200), 12), 0);
  }
}

TEST(SweepBoxPlot, GateBoundIsADashedRedLineAtItsValue) {
  PlotArea area;
  const cv::Mat img = DrawBoxPlot(TwoBoxes(), &area);
  const int row = Round(area.YToPixel(0.45));
  const int x0 = area.rect.x + 2, x1 = area.rect.x + area.rect.width - 3;
  const double on = static_cast<double>(CountInRow(img, row, x0, x1, kRed)) / (x1 - x0 + 1);
  EXPECT_GT(on, 0.35);
  EXPECT_LT(on, 0.85) << "dashed, not solid";
  EXPECT_EQ(CountInRow(img, row + 8, x0, x1, kRed), 0);
  EXPECT_EQ(CountInRow(img, row - 8, x0, x1, kRed), 0);
}

TEST(SweepBoxPlot, NumbersLongVariantNamesAndAddsAKey) {
  BoxPlotInput in = TwoBoxes();
  in.names = {"slam.min_descriptor_matches=6,camera.width_px=640,slam.some_other_key=0.5",
              "slam.min_descriptor_matches=10,camera.width_px=320,slam.some_other_key=0.7"};
  const cv::Mat img = DrawBoxPlot(in);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900);
  EXPECT_GT(img.rows, 560) << "rows for the key below the plot";
}

TEST(SweepBoxPlot, NoFiniteValueGivesNoFigure) {
  BoxPlotInput in = TwoBoxes();
  in.values = {{std::nan("")}, {}};
  EXPECT_TRUE(DrawBoxPlot(in).empty());
  in.values = {};
  EXPECT_TRUE(DrawBoxPlot(in).empty());
}

TEST(SweepBoxPlot, OneEmptyVariantStillDrawsTheOther) {
  BoxPlotInput in = TwoBoxes();
  in.values[1] = {};
  EXPECT_FALSE(DrawBoxPlot(in).empty());
}

TEST(SweepBoxPlot, SameInputGivesTheSamePixels) {
  const cv::Mat a = DrawBoxPlot(TwoBoxes()), b = DrawBoxPlot(TwoBoxes());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(SweepAneesFigure, DrawsBoundsDashedAndThreeAsAReference) {
  AneesFigureInput in;
  in.anees = std::vector<double>(200, 3.2);
  for (size_t k = 0; k < in.anees.size(); ++k) in.anees[k] = 3.0 + std::sin(k * 0.1);
  in.bounds = {2.2, 3.9};
  in.runs = 6;
  PlotArea area;
  const cv::Mat img = DrawAneesFigure(in, &area);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(900, 480));
  EXPECT_FALSE(area.log_y) << "a narrow range stays linear";
  const int x0 = area.rect.x + 2, x1 = area.rect.x + area.rect.width - 3;
  for (double b : {2.2, 3.9}) {
    const double on =
        static_cast<double>(CountInRow(img, Round(area.YToPixel(b)), x0, x1, kGrey, 30)) /
        (x1 - x0);
    EXPECT_GT(on, 0.3) << b;
    EXPECT_LT(on, 0.85) << b;
  }
  const int ref = Round(area.YToPixel(3.0));
  EXPECT_GT(CountInRow(img, ref, x0, x1, figure::kTruth, 40), (x1 - x0) / 2)
      << "3: a solid green line";
  // The series: at tick 16 (sin(1.6) ~ 1) the blue line is near 4.
  const int u = Round(area.XToPixel(16));
  const int v = Round(area.YToPixel(3.0 + std::sin(1.6)));
  EXPECT_GT(CountInColumn(img, u, v - 3, v + 3, kBlue, 60), 0);
}

TEST(SweepAneesFigure, WideRangeUsesALogAxis) {
  AneesFigureInput in;
  in.anees = {0.5, 2.0, 50.0, 900.0};
  in.bounds = {2.0, 4.0};
  PlotArea area;
  ASSERT_FALSE(DrawAneesFigure(in, &area).empty());
  EXPECT_TRUE(area.log_y);
  EXPECT_LT(area.YToPixel(100.0), area.YToPixel(10.0));
  EXPECT_NEAR(area.YToPixel(10.0) - area.YToPixel(100.0), area.YToPixel(1.0) - area.YToPixel(10.0),
              1e-9);
}

TEST(SweepAneesFigure, NoFiniteValueGivesNoFigure) {
  AneesFigureInput in;
  in.anees = {std::nan(""), INFINITY};
  in.bounds = {2.0, 4.0};
  EXPECT_TRUE(DrawAneesFigure(in).empty());
  in.anees = {};
  EXPECT_TRUE(DrawAneesFigure(in).empty());
}

TEST(SweepGridFigure, MediansSitAtTheirGridValuesWithErrorBars) {
  GridFigureInput in;
  in.title = "median ate_rmse_m";
  in.x_label = "slam.min_descriptor_matches";
  in.y_label = "ate_rmse_m";
  in.x = {6, 8, 10};
  in.median = {0.1, 0.2, 0.15};
  in.median_ci = {{0.05, 0.14}, {0.15, 0.3}, {std::nan(""), std::nan("")}};
  in.bounds = {{0.25, "median <= 0.25"}};
  PlotArea area;
  const cv::Mat img = DrawGridFigure(in, &area);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(900, 520));
  for (size_t i = 0; i < 3; ++i) {
    const cv::Point c(Round(area.XToPixel(in.x[i])), Round(area.YToPixel(in.median[i])));
    EXPECT_TRUE(Near(img.at<cv::Vec3b>(c), kBlue)) << "median dot " << i;
  }
  // The interval of x = 8 spans 0.15 .. 0.3 in the bar's colour (above the dot).
  const int u = Round(area.XToPixel(8));
  const int top = Round(area.YToPixel(0.3)), below_dot = Round(area.YToPixel(0.2)) - 8;
  EXPECT_GT(CountInColumn(img, u, top, below_dot, cv::Scalar(110, 80, 40), 40),
            (below_dot - top) / 2);
  EXPECT_GT(CountInRow(img, Round(area.YToPixel(0.25)), area.rect.x + 2,
                       area.rect.x + area.rect.width - 3, kRed),
            area.rect.width / 3);
}

TEST(SweepGridFigure, NoFiniteMedianGivesNoFigure) {
  GridFigureInput in;
  in.x = {6, 8};
  in.median = {std::nan(""), std::nan("")};
  EXPECT_TRUE(DrawGridFigure(in).empty());
}

TEST(SweepPareto, FrontHoldsTheUndominatedPointsSortedBySpeed) {
  const std::vector<ParetoPoint> pts = {{"a", 1.0, 0.1},          {"b", 2.0, 0.2}, {"c", 1.5, 0.3},
                                        {"d", std::nan(""), 0.0}, {"e", 0.5, 0.1}, {"f", 2.0, 0.2}};
  // c is dominated by b; e by a (slower, same error); b and f tie: neither dominates.
  EXPECT_EQ(ParetoFront(pts), (std::vector<int>{0, 1, 5}));
  EXPECT_TRUE(ParetoFront({}).empty());
}

TEST(SweepPareto, FigureHighlightsTheFront) {
  ParetoFigureInput in;
  in.x_label = "real_time_factor";
  in.y_label = "final_position_error_m";
  in.points = {{"fast", 3.0, 0.3}, {"slow", 1.0, 0.1}, {"bad", 1.5, 0.4}};
  PlotArea area;
  const cv::Mat img = DrawParetoFigure(in, &area);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), cv::Size(900, 600));
  const auto at = [&](const ParetoPoint& p) {
    return img.at<cv::Vec3b>(Round(area.YToPixel(p.y)), Round(area.XToPixel(p.x)));
  };
  EXPECT_TRUE(Near(at(in.points[0]), kRed));
  EXPECT_TRUE(Near(at(in.points[1]), kRed));
  EXPECT_TRUE(Near(at(in.points[2]), cv::Scalar(150, 150, 150), 20)) << "dominated: grey";
  in.points = {{"x", std::nan(""), 0.1}};
  EXPECT_TRUE(DrawParetoFigure(in).empty());
}

// A plan made from a spec text (no scenario is loaded).
SweepPlan PlanOf(const testing::TempDir& dir, const std::string& grid_and_gates) {
  dir.Write("s.yaml", "scene: x.xml\n");
  return MakePlan(
      ParseSweepSpec("scenarios: [s.yaml]\nseeds: 1-3\n" + grid_and_gates, dir / "spec.yaml"));
}

TEST(SweepFigurePlan, SingleNumericGridAxisOnlyForOneAxisOfNumbers) {
  testing::TempDir dir;
  std::string key;
  const auto one =
      SingleNumericGridAxis(PlanOf(dir, "grid: {slam.min_descriptor_matches: [6, 10]}\n"), &key);
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(*one, (std::vector<double>{6, 10}));
  EXPECT_EQ(key, "slam.min_descriptor_matches");
  EXPECT_FALSE(SingleNumericGridAxis(PlanOf(dir, "")).has_value()) << "no grid";
  EXPECT_FALSE(
      SingleNumericGridAxis(
          PlanOf(dir,
                 "grid: {slam.min_descriptor_matches: [6, 10], camera.width_px: [160, 320]}\n"))
          .has_value());
}

TEST(SweepFigurePlan, FigureMetricsAreTheGatedOnesElseFinalPositionError) {
  testing::TempDir dir;
  EXPECT_EQ(SweepFigureMetrics(PlanOf(dir,
                                      "gates:\n  pass_rate: {min: 0.5}\n"
                                      "  ate_rmse_m: {median: {max: 0.2}, p90: {max: 0.4}}\n"
                                      "  anees_pose: {within_chi2_95: true}\n"
                                      "  final_heading_error_deg: {max: {max: 5}}\n")),
            (std::vector<std::string>{"ate_rmse_m", "final_heading_error_deg"}));
  EXPECT_EQ(SweepFigureMetrics(PlanOf(dir, "gates:\n  pass_rate: {min: 0.5}\n")),
            (std::vector<std::string>{"final_position_error_m"}));
}

TEST(SweepFigureFiles, WritesEachFigureWithDataAndSkipsTheOthers) {
  testing::TempDir dir;
  const SweepPlan plan = PlanOf(dir,
                                "grid: {slam.min_descriptor_matches: [6, 10]}\n"
                                "gates:\n  ate_rmse_m: {median: {max: 0.2}}\n"
                                "  landmark_rmse_m: {median: {max: 0.2}}\n"
                                "  anees_pose: {within_chi2_95: true}\n");
  std::vector<TrialResult> results;
  for (const auto& t : plan.trials) {
    TrialResult r;
    r.trial = &t;
    r.ran = r.has_report = true;
    r.exit_code = 0;
    r.status = TrialStatus::kPassed;
    r.passed = true;
    r.metrics["ate_rmse_m"] = 0.05 * (t.index + 1);
    r.metrics["final_position_error_m"] = 0.02 * (t.index + 1);
    r.metrics["landmark_rmse_m"] = std::nan("");  // never defined: no figure
    r.timing["real_time_factor"] = 4.0 - 0.5 * t.variant;
    r.nees_pose = {INFINITY, 2.5, 3.0, 3.5, 3.1};
    results.push_back(r);
  }
  const auto variants = SummariseSweep(plan, results);
  const OutputDir out(dir / "sweep");
  const auto files = WriteSweepFigures(out, plan, results, variants);
  EXPECT_EQ(files, (std::vector<std::string>{"figures/box_ate_rmse_m.png",
                                             "figures/grid_ate_rmse_m.png", "figures/pareto.png",
                                             "figures/anees_0_s.png", "figures/anees_1_s.png"}));
  for (const auto& f : files) {
    const cv::Mat img = cv::imread((out.path() / f).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << f;
    EXPECT_GT(Distinct(img), 10) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(out.path() / "figures/box_landmark_rmse_m.png"));
}

TEST(SweepFigureFiles, NoTrialWithAReportWritesNoFigure) {
  testing::TempDir dir;
  const SweepPlan plan = PlanOf(dir, "gates:\n  ate_rmse_m: {median: {max: 0.2}}\n");
  std::vector<TrialResult> results;
  for (const auto& t : plan.trials) {
    TrialResult r;
    r.trial = &t;  // not run
    results.push_back(r);
  }
  const auto variants = SummariseSweep(plan, results);
  EXPECT_TRUE(WriteSweepFigures(OutputDir(dir / "sweep"), plan, results, variants).empty());
}

}  // namespace
}  // namespace salsa::harness
