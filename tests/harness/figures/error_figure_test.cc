#include "harness/figures/error_figure.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/figures/figure_style.h"
#include "tests/harness/figures/figure_test_util.h"

namespace salsa::harness {
namespace {

using testing::TopmostRow;

// 101 samples over 10 m; SLAM error zero everywhere unless set.
ErrorFigureInput Flat() {
  ErrorFigureInput in;
  for (int i = 0; i <= 100; ++i) in.distance_m.push_back(0.1 * i);
  in.slam_position_error_m.assign(101, 0.0);
  in.slam_heading_error_deg.assign(101, 0.0);
  in.title = "errors";
  return in;
}

int MidRow(const cv::Rect& r) {
  return r.y + r.height / 2;
}

TEST(ErrorFigure, APeakRisesAboveTheMiddleAndAFlatSeriesStaysLow) {
  ErrorFigureInput peak = Flat();
  peak.slam_position_error_m.back() = 1.0;  // the largest value, at the end
  peak.slam_heading_error_deg[50] = 4.0;
  const ErrorFigureLayout L = LayoutErrorFigure(peak);
  const cv::Mat with_peak = DrawErrorFigure(peak);
  ASSERT_EQ(with_peak.size(), L.image_size);
  const int peak_top = TopmostRow(with_peak, L.position_plot, figure::kEstimate);
  ASSERT_GE(peak_top, 0);
  EXPECT_LT(peak_top, MidRow(L.position_plot));
  const int heading_top = TopmostRow(with_peak, L.heading_plot, figure::kEstimate);
  ASSERT_GE(heading_top, 0);
  EXPECT_LT(heading_top, MidRow(L.heading_plot));

  const cv::Mat flat = DrawErrorFigure(Flat());
  const int flat_top = TopmostRow(flat, L.position_plot, figure::kEstimate);
  ASSERT_GE(flat_top, 0);  // drawn, on the bottom axis
  EXPECT_GT(flat_top, MidRow(L.position_plot));
}

TEST(ErrorFigure, TheSigmaBandCoversFromZeroToTheBound) {
  ErrorFigureInput in = Flat();
  in.sigma2_position_m.assign(101, 0.5);
  in.sigma2_heading_deg.assign(101, 2.0);
  in.dr_position_error_m.assign(101, 0.2);
  const ErrorFigureLayout L = LayoutErrorFigure(in);
  const cv::Mat img = DrawErrorFigure(in);
  testing::MaybeDump(img, "error_figure_band");
  // The axis runs to 0.6 m (0.5 + 5% headroom, rounded up to a 0.1 tick):
  // the band fills the column from the bottom up to 5/6 of the height.
  const cv::Rect column(L.position_plot.x + L.position_plot.width / 3, L.position_plot.y, 1,
                        L.position_plot.height);
  const int band_top = TopmostRow(img, column, figure::kSigmaBand, 6);
  ASSERT_GE(band_top, 0);
  const double frac =
      1.0 - static_cast<double>(band_top - L.position_plot.y) / (L.position_plot.height - 1);
  EXPECT_NEAR(frac, 0.5 / 0.6, 0.03);
  // Inside the band, off the grid lines and the dead-reckoning line: 0.35 m.
  const int row = L.position_plot.y +
                  static_cast<int>(std::lround((L.position_plot.height - 1) * (1.0 - 0.35 / 0.6)));
  EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(row, column.x), figure::kSigmaBand, 6))
      << img.at<cv::Vec3b>(row, column.x);
  // And not above the bound: 0.55 m.
  const int above =
      L.position_plot.y +
      static_cast<int>(std::lround((L.position_plot.height - 1) * (1.0 - 0.55 / 0.6)));
  EXPECT_TRUE(testing::Near(img.at<cv::Vec3b>(above, column.x), figure::kWhite, 0));
}

TEST(ErrorFigure, NonFiniteValuesAreSkipped) {
  ErrorFigureInput in = Flat();
  in.slam_position_error_m[10] = NAN;
  in.slam_position_error_m[11] = INFINITY;
  in.slam_heading_error_deg[3] = -NAN;
  in.distance_m[40] = NAN;
  in.dr_position_error_m.assign(50, NAN);  // short, and all NaN
  in.sigma2_heading_deg = {1.0, NAN, 1.0};
  const ErrorFigureLayout L = LayoutErrorFigure(in);
  const cv::Mat img = DrawErrorFigure(in);
  EXPECT_EQ(img.size(), L.image_size);
  EXPECT_GE(TopmostRow(img, L.position_plot, figure::kEstimate), 0);
}

TEST(ErrorFigure, SignedHeadingErrorsGoBelowZero) {
  ErrorFigureInput in = Flat();
  in.slam_heading_error_deg.assign(101, -3.0);
  in.slam_heading_error_deg[0] = 1.0;
  const ErrorFigureLayout L = LayoutErrorFigure(in);
  const cv::Mat img = DrawErrorFigure(in);
  const cv::Rect lower_half(L.heading_plot.x + 10, MidRow(L.heading_plot),
                            L.heading_plot.width - 20, L.heading_plot.height / 2);
  EXPECT_GE(TopmostRow(img, lower_half, figure::kEstimate), 0);
}

TEST(ErrorFigure, EmptyInputGivesEmptyAxes) {
  const cv::Mat img = DrawErrorFigure(ErrorFigureInput{});
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.size(), LayoutErrorFigure(ErrorFigureInput{}).image_size);
}

TEST(FigureStyle, TicksAreNiceAndCoverTheRange) {
  const figure::Ticks t = figure::NiceTicks(0.0, 0.93);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_NEAR(t.values.back(), 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(figure::NiceTicks(0.0, 40.0).step, 10.0);
  EXPECT_DOUBLE_EQ(figure::NiceTicks(-3.0, 3.0).step, 1.0);
  EXPECT_EQ(figure::FormatTick(0.4, 0.2), "0.4");
  EXPECT_EQ(figure::FormatTick(-1e-17, 0.05), "0.00");
  EXPECT_EQ(figure::FormatTick(20.0, 10.0), "20");
}

}  // namespace
}  // namespace salsa::harness
