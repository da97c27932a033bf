#include "harness/metrics/fault_metrics.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace salsa::harness {
namespace {

double PositionSigma(const Eigen::Matrix3d& cov) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov.topLeftCorner<2, 2>());
  return std::sqrt(std::max(0.0, es.eigenvalues()(1)));
}

}  // namespace

void AddMetrics(const FaultCounts& c, std::map<std::string, double>* out) {
  auto& m = *out;
  m["fault_frames_dropped"] = c.frames_dropped;
  m["fault_frames_frozen"] = c.frames_frozen;
  m["fault_scans_dropped"] = c.scans_dropped;
  m["fault_spurious_returns"] = static_cast<double>(c.spurious_returns);
  m["fault_noisy_frames"] = c.noisy_frames;
  m["fault_blurred_frames"] = c.blurred_frames;
  m["fault_dimmed_frames"] = c.dimmed_frames;
  m["fault_objects_moved"] = c.objects_moved;
  m["fault_kidnaps"] = c.motion.kidnaps;
  m["fault_odometry_spikes"] = c.motion.odometry_spikes;
  m["fault_slip_ticks"] = c.motion.slip_ticks;
}

double OutageSigmaGrowth(const std::vector<double>& t_s,
                         const std::vector<Eigen::Matrix3d>& covariances,
                         const std::vector<std::pair<double, double>>& outages) {
  assert(t_s.size() == covariances.size());
  double growth = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [from_s, to_s] : outages) {
    int before = -1, last = -1;
    for (std::size_t i = 0; i < t_s.size(); ++i) {
      if (t_s[i] < from_s) before = static_cast<int>(i);
      if (t_s[i] >= from_s && t_s[i] < to_s) last = static_cast<int>(i);
    }
    if (last < 0) continue;
    const double start = before >= 0 ? PositionSigma(covariances[before]) : 0.0;
    const double g = PositionSigma(covariances[last]) - start;
    growth = std::isnan(growth) ? g : std::max(growth, g);
  }
  return growth;
}

MovedObjectMetrics ComputeMovedObjectMetrics(const std::vector<ObservationOfObject>& observations,
                                             const std::map<int, int>& landmark_first_frame,
                                             const std::vector<ObjectMove>& moves) {
  MovedObjectMetrics m;
  for (const auto& o : observations) {
    for (const auto& mv : moves) {
      if (mv.first_camera_frame < 0 || o.truth_object != mv.body_name ||
          o.frame < mv.first_camera_frame)
        continue;
      ++m.observations;
      if (!o.associated || o.landmark_id < 0) break;
      const auto it = landmark_first_frame.find(o.landmark_id);
      if (it != landmark_first_frame.end() && it->second < mv.first_camera_frame)
        ++m.stale_associations;
      break;  // one count per observation
    }
  }
  return m;
}

void AddMetrics(const MovedObjectMetrics& m, std::map<std::string, double>* out) {
  (*out)["moved_object_observations"] = m.observations;
  (*out)["moved_object_stale_associations"] = m.stale_associations;
}

}  // namespace salsa::harness
