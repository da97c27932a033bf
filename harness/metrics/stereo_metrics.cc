#include "harness/metrics/stereo_metrics.h"

#include <cmath>
#include <limits>

#include "core/geometry/angles.h"

namespace salsa::harness {

Eigen::Vector2d StereoError(const StereoSample& s) {
  const Eigen::Vector2d q = s.robot_truth.InverseTransform(s.object_world_m);
  return {s.range_m - q.norm(), geometry::WrapAngle(s.bearing_rad - std::atan2(q.y(), q.x()))};
}

StereoMetrics ComputeStereoMetrics(const std::vector<StereoSample>& samples) {
  StereoMetrics m;
  m.observations = static_cast<int>(samples.size());
  if (samples.empty()) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    m.stereo_range_mean_error_m = m.stereo_range_rmse_m = m.stereo_range_within_2sigma_frac = kNaN;
    m.stereo_bearing_mean_error_deg = m.stereo_bearing_rmse_deg = kNaN;
    m.stereo_bearing_within_2sigma_frac = kNaN;
    return m;
  }
  double sum_r = 0.0, sum_r2 = 0.0, sum_b = 0.0, sum_b2 = 0.0;
  int in_r = 0, in_b = 0;
  for (const StereoSample& s : samples) {
    const Eigen::Vector2d e = StereoError(s);
    const double e_r = e.x(), e_b = e.y();
    sum_r += e_r;
    sum_r2 += e_r * e_r;
    sum_b += e_b;
    sum_b2 += e_b * e_b;
    if (std::abs(e_r) <= 2.0 * std::sqrt(s.covariance(0, 0))) ++in_r;
    if (std::abs(e_b) <= 2.0 * std::sqrt(s.covariance(1, 1))) ++in_b;
  }
  const double n = static_cast<double>(samples.size());
  m.stereo_range_mean_error_m = sum_r / n;
  m.stereo_range_rmse_m = std::sqrt(sum_r2 / n);
  m.stereo_range_within_2sigma_frac = in_r / n;
  m.stereo_bearing_mean_error_deg = geometry::RadToDeg(sum_b / n);
  m.stereo_bearing_rmse_deg = geometry::RadToDeg(std::sqrt(sum_b2 / n));
  m.stereo_bearing_within_2sigma_frac = in_b / n;
  return m;
}

}  // namespace salsa::harness
