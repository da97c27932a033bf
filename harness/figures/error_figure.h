// The error figure of a run: position error (m) and heading error (deg)
// against distance travelled (m), two stacked plots, each with the SLAM
// estimate, dead reckoning and the filter's own 2σ bound, so one sees whether
// the error stays inside what the filter claims.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace salsa::harness {

// One sample per index. slam_* must match distance_m in length; dr_* and
// sigma2_* may be empty (not drawn). A longer vector is cut to distance_m's
// length, a shorter one drawn as far as it goes. Non-finite values are
// skipped (the line breaks there).
struct ErrorFigureInput {
  std::vector<double> distance_m;  // distance travelled at each sample, m
  std::vector<double> slam_position_error_m, slam_heading_error_deg;
  std::vector<double> dr_position_error_m, dr_heading_error_deg;
  // The filter's 2σ bounds from each sample's pose covariance P (x, y, θ).
  // Position: 2·sqrt(λ_max(P_xy)), two standard deviations along the worst
  // direction (the caller may pass 2·sqrt(trace P_xy), the 2σ of the radial
  // error, instead; the figure draws whichever it gets).
  // Heading: 2·sqrt(P_θθ), converted to degrees.
  std::vector<double> sigma2_position_m, sigma2_heading_deg;
  std::string title;
  cv::Size size_px{960, 720};  // whole figure, at least 400 × 300 (smaller is raised)
};

// Where the plot areas lie (the rectangles inside the axes).
struct ErrorFigureLayout {
  cv::Size image_size;
  cv::Rect position_plot;
  cv::Rect heading_plot;
};
ErrorFigureLayout LayoutErrorFigure(const ErrorFigureInput& input);

// The figure, CV_8UC3 BGR. Axes: x from the first to the last finite distance,
// y from min(0, data) to the largest value or bound, both widened to whole
// ticks of step 1, 2 or 5 × 10^k, with grid lines at the ticks. Series: SLAM
// solid red, dead reckoning dashed dark grey, 2σ a light-red band from 0 to
// +2σ (from −2σ to +2σ where the plot's errors are signed, i.e. any is < 0).
// With no finite sample, empty axes over [0, 1].
cv::Mat DrawErrorFigure(const ErrorFigureInput& input);

}  // namespace salsa::harness
