// Trajectory accuracy: an estimated robot path scored against the true one.
//
// Inputs are time-aligned: truth[i] and estimate[i] are the same instant, and
// both vectors have the same length (asserted). A metric that is undefined for
// the input (an empty path; RPE on a path shorter than one window) is NaN.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"

namespace salsa::harness {

using geometry::Pose2;

// Distance travelled along the true path up to each sample:
//   d[0] = 0,  d[i] = d[i-1] + |p_truth[i] - p_truth[i-1]|   (metres).
std::vector<double> TravelledDistance(const std::vector<Pose2>& truth);

// Absolute trajectory error in the shared world frame, no alignment:
//   ate_rmse_m = sqrt( (1/N) * sum_i |p_est[i] - p_truth[i]|^2 ).
double AteRmse(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate);

// The rigid transform A (rotation R(phi), translation t; no scale) that
// minimises sum_i |R p_est[i] + t - p_truth[i]|^2 — the 2-D Horn/Umeyama
// solution: with centroids mu_e, mu_t and centred points e_i, g_i,
//   phi = atan2( sum_i (e_i x g_i), sum_i (e_i . g_i) ),  t = mu_t - R mu_e.
// Headings play no part. Identity for an empty path.
Pose2 AlignSe2(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate);

// ATE after that alignment:
//   ate_aligned_rmse_m = sqrt( (1/N) * sum_i |R p_est[i] + t - p_truth[i]|^2 ).
double AteAlignedRmse(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate);

// Relative pose error per metre travelled. For every sample i, j(i) is the
// first later sample with d[j] - d[i] >= window_m - kRpeWindowTie_m (d:
// TravelledDistance); samples without one are skipped. With relative motions
//   Q = truth[i]^-1 ∘ truth[j],  P = estimate[i]^-1 ∘ estimate[j],
//   e_i = |translation(Q^-1 ∘ P)| / (d[j] - d[i]),
//   rpe_trans_per_m = mean_i e_i   (metres of error per metre travelled).
// NaN when no sample has a window.
// A window short of window_m by less than this reaches it. Travelled distances
// are sums of steps (a drive's ticks are all 8 mm long), so a window exactly
// window_m long comes out a few ulps either side of it, and without the
// tolerance the last bit of a sum would pick which sample closes the window.
inline constexpr double kRpeWindowTie_m = 1e-9;

double RpeTransPerMetre(const std::vector<Pose2>& truth, const std::vector<Pose2>& estimate,
                        double window_m = 1.0);

// One point of the error-over-distance plot.
struct TrajectoryErrorSample {
  double distance_m = 0.0;         // d[i], travelled along the true path
  double position_error_m = 0.0;   // |p_est[i] - p_truth[i]|
  double heading_error_deg = 0.0;  // WrapAngle(theta_est - theta_truth) in degrees, signed
};

struct TrajectoryMetrics {
  double ate_rmse_m = 0.0;              // AteRmse
  double ate_aligned_rmse_m = 0.0;      // AteAlignedRmse
  double rpe_trans_per_m = 0.0;         // RpeTransPerMetre with rpe_window_m
  double final_position_error_m = 0.0;  // |p_est[N-1] - p_truth[N-1]|
  double final_heading_error_deg =
      0.0;                            // |WrapAngle(theta_est[N-1] - theta_truth[N-1])| in degrees
  double max_position_error_m = 0.0;  // max_i |p_est[i] - p_truth[i]|
  std::vector<TrajectoryErrorSample> series;  // one per sample
};

struct TrajectoryMetricsOptions {
  double rpe_window_m = 1.0;  // RPE window of travelled distance, metres, > 0

  // nullopt when valid, else a message naming the field and its value.
  std::optional<std::string> Validate() const;
};

// All of the above at once. Every scalar is NaN for an empty path.
TrajectoryMetrics ComputeTrajectoryMetrics(const std::vector<Pose2>& truth,
                                           const std::vector<Pose2>& estimate,
                                           const TrajectoryMetricsOptions& options = {});

}  // namespace salsa::harness
