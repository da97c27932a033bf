#include "harness/metrics/trajectory_metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "core/geometry/angles.h"
#include "core/options_message.h"

namespace salsa::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double PositionError(const Pose2& truth, const Pose2& estimate) {
  return std::hypot(estimate.x_m - truth.x_m, estimate.y_m - truth.y_m);
}

}  // namespace

std::vector<double> TravelledDistance(const std::vector<Pose2>& truth) {
  std::vector<double> d(truth.size(), 0.0);
  for (size_t i = 1; i < truth.size(); ++i) d[i] = d[i - 1] + PositionError(truth[i - 1], truth[i]);
  return d;
}

double AteRmse(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate) {
  assert(truth.size() == estimate.size());
  if (truth.empty()) return kNaN;
  double sum_sq = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double e = PositionError(truth[i], estimate[i]);
    sum_sq += e * e;
  }
  return std::sqrt(sum_sq / static_cast<double>(truth.size()));
}

Pose2 AlignSe2(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate) {
  assert(truth.size() == estimate.size());
  if (truth.empty()) return {};
  const double n = static_cast<double>(truth.size());
  Eigen::Vector2d mu_t = Eigen::Vector2d::Zero(), mu_e = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < truth.size(); ++i) {
    mu_t += truth[i].translation();
    mu_e += estimate[i].translation();
  }
  mu_t /= n;
  mu_e /= n;
  double cross = 0.0, dot = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const Eigen::Vector2d e = estimate[i].translation() - mu_e;
    const Eigen::Vector2d g = truth[i].translation() - mu_t;
    cross += e.x() * g.y() - e.y() * g.x();
    dot += e.dot(g);
  }
  const double phi = std::atan2(cross, dot);
  const double c = std::cos(phi), s = std::sin(phi);
  const Eigen::Vector2d t =
      mu_t - Eigen::Vector2d(c * mu_e.x() - s * mu_e.y(), s * mu_e.x() + c * mu_e.y());
  return {t.x(), t.y(), phi};
}

double AteAlignedRmse(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate) {
  assert(truth.size() == estimate.size());
  if (truth.empty()) return kNaN;
  const Pose2 a = AlignSe2(truth, estimate);
  double sum_sq = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    sum_sq += (a.Transform(estimate[i].translation()) - truth[i].translation()).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(truth.size()));
}

double RpeTransPerMetre(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate,
                        double window_m) {
  assert(truth.size() == estimate.size());
  assert(window_m > 0.0);
  const std::vector<double> d = TravelledDistance(truth);
  double sum = 0.0;
  int count = 0;
  size_t j = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    // d is non-decreasing, so j(i) never moves backwards.
    j = std::max(j, i + 1);
    while (j < truth.size() && d[j] - d[i] < window_m - kRpeWindowTie_m) ++j;
    if (j >= truth.size()) break;
    const Pose2 q = truth[i].Inverse().Compose(truth[j]);
    const Pose2 p = estimate[i].Inverse().Compose(estimate[j]);
    const Pose2 err = q.Inverse().Compose(p);
    sum += std::hypot(err.x_m, err.y_m) / (d[j] - d[i]);
    ++count;
  }
  return count > 0 ? sum / count : kNaN;
}

std::optional<std::string> TrajectoryMetricsOptions::Validate() const {
  if (!(rpe_window_m > 0.0)) return core::WithValue("rpe_window_m must be > 0", rpe_window_m);
  return std::nullopt;
}

TrajectoryMetrics ComputeTrajectoryMetrics(const std::vector<Pose2>& truth,
                                           const std::vector<Pose2>& estimate,
                                           const TrajectoryMetricsOptions& options) {
  assert(truth.size() == estimate.size());
  TrajectoryMetrics m;
  m.ate_rmse_m = AteRmse(truth, estimate);
  m.ate_aligned_rmse_m = AteAlignedRmse(truth, estimate);
  m.rpe_trans_per_m = RpeTransPerMetre(truth, estimate, options.rpe_window_m);
  if (truth.empty()) {
    m.final_position_error_m = m.final_heading_error_deg = m.max_position_error_m = kNaN;
    return m;
  }
  const std::vector<double> d = TravelledDistance(truth);
  m.series.reserve(truth.size());
  m.max_position_error_m = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    TrajectoryErrorSample s;
    s.distance_m = d[i];
    s.position_error_m = PositionError(truth[i], estimate[i]);
    s.heading_error_deg =
        geometry::RadToDeg(geometry::WrapAngle(estimate[i].theta_rad - truth[i].theta_rad));
    m.max_position_error_m = std::max(m.max_position_error_m, s.position_error_m);
    m.series.push_back(s);
  }
  m.final_position_error_m = m.series.back().position_error_m;
  m.final_heading_error_deg = std::abs(m.series.back().heading_error_deg);
  return m;
}

}  // namespace salsa::harness
