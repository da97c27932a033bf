// Filter consistency: is the pose covariance the EKF reports honest about its
// actual error?
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"

namespace salsa::harness {

// The two-sided 95 % acceptance interval of chi^2 with 3 degrees of freedom,
// the distribution of a consistent filter's pose NEES at one step.
struct NeesBounds {
  double lower = 0.216;  // chi^2_3 quantile 0.025
  double upper = 9.348;  // chi^2_3 quantile 0.975
  double spike = 16.27;  // chi^2_3 quantile 0.999: a step above it is a spike
};

struct ConsistencyMetrics {
  double nees_pose_mean = 0.0;  // (1/N) * sum_i nees_i; 3 for a consistent filter
  double nees_pose_in_bounds_frac =
      0.0;               // #{i : lower <= nees_i <= upper} / N; ~0.95 if consistent
  int samples = 0;       // N
  int spikes = 0;        // #{i : nees_i > spike}: the estimate far off its own bounds (a kidnap?)
  int first_spike = -1;  // the first such i, -1 when none
};

// NEES over one run, each step's slam::PoseNees (core/slam/consistency.h:
// e = (x_est - x_truth, y_est - y_truth, WrapAngle(theta_est - theta_truth)),
// nees_i = e^T P^-1 e, +infinity when P is not positive definite); truth,
// estimate and covariances are time-aligned and of equal length (asserted).
// Both fractions are NaN for N = 0.
ConsistencyMetrics ComputeConsistency(const std::vector<geometry::Pose2>& truth,
                                      const std::vector<geometry::Pose2>& estimate,
                                      const std::vector<Eigen::Matrix3d>& covariances,
                                      const NeesBounds& bounds = {});

}  // namespace salsa::harness
