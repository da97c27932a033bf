#include "harness/metrics/consistency.h"

#include <cassert>
#include <limits>

#include "core/slam/consistency.h"

namespace salsa::harness {

ConsistencyMetrics ComputeConsistency(const std::vector<geometry::Pose2>& truth,
                                      const std::vector<geometry::Pose2>& estimate,
                                      const std::vector<Eigen::Matrix3d>& covariances,
                                      const NeesBounds& bounds) {
  assert(truth.size() == estimate.size() && truth.size() == covariances.size());
  ConsistencyMetrics m;
  m.samples = static_cast<int>(truth.size());
  if (truth.empty()) {
    m.nees_pose_mean = m.nees_pose_in_bounds_frac = std::numeric_limits<double>::quiet_NaN();
    return m;
  }
  double sum = 0.0;
  int inside = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double nees = slam::PoseNees(estimate[i], covariances[i], truth[i]);
    sum += nees;
    if (nees >= bounds.lower && nees <= bounds.upper) ++inside;
    if (nees > bounds.spike) {
      if (m.spikes++ == 0) m.first_spike = static_cast<int>(i);
    }
  }
  m.nees_pose_mean = sum / m.samples;
  m.nees_pose_in_bounds_frac = static_cast<double>(inside) / m.samples;
  return m;
}

}  // namespace salsa::harness
