#include "harness/metrics/metric_map.h"

namespace salsa::harness {
namespace {

void Put(MetricMap* out, std::string_view prefix, const char* name, double v) {
  (*out)[std::string(prefix) + name] = v;
}

}  // namespace

void AddMetrics(const TrajectoryMetrics& m, std::string_view prefix, MetricMap* out) {
  Put(out, prefix, "ate_rmse_m", m.ate_rmse_m);
  Put(out, prefix, "ate_aligned_rmse_m", m.ate_aligned_rmse_m);
  Put(out, prefix, "rpe_trans_per_m", m.rpe_trans_per_m);
  Put(out, prefix, "final_position_error_m", m.final_position_error_m);
  Put(out, prefix, "final_heading_error_deg", m.final_heading_error_deg);
  Put(out, prefix, "max_position_error_m", m.max_position_error_m);
}

void AddMetrics(const ConsistencyMetrics& m, MetricMap* out) {
  Put(out, "", "nees_pose_mean", m.nees_pose_mean);
  Put(out, "", "nees_pose_in_bounds_frac", m.nees_pose_in_bounds_frac);
  Put(out, "", "nees_pose_spikes", m.spikes);
}

void AddMetrics(const LandmarkMetrics& m, MetricMap* out) {
  Put(out, "", "landmarks_mapped", m.landmarks_mapped);
  Put(out, "", "objects_mapped", m.objects_mapped);
  Put(out, "", "duplicate_landmarks", m.duplicate_landmarks);
  Put(out, "", "false_landmarks", m.false_landmarks);
  Put(out, "", "landmark_rmse_m", m.landmark_rmse_m);
  Put(out, "", "object_landmark_rmse_m", m.object_landmark_rmse_m);
  Put(out, "", "false_landmark_frac", m.false_landmark_frac);
  Put(out, "", "duplicate_landmark_frac", m.duplicate_landmark_frac);
}

void AddMetrics(const AssociationMetrics& m, MetricMap* out) {
  Put(out, "", "correct_associations", m.correct_associations);
  Put(out, "", "association_errors", m.association_errors);
  Put(out, "", "association_error_frac", m.association_error_frac);
  Put(out, "", "unassociated_observations", m.unassociated_observations);
}

void AddMetrics(const DetectionMetrics& m, MetricMap* out) {
  Put(out, "", "detection_precision", m.detection_precision);
  Put(out, "", "detection_recall", m.detection_recall);
  Put(out, "", "features_per_frame", m.features_per_frame);
}

void AddMetrics(const StereoMetrics& m, MetricMap* out) {
  Put(out, "", "stereo_range_mean_error_m", m.stereo_range_mean_error_m);
  Put(out, "", "stereo_range_rmse_m", m.stereo_range_rmse_m);
  Put(out, "", "stereo_range_within_2sigma_frac", m.stereo_range_within_2sigma_frac);
  Put(out, "", "stereo_bearing_mean_error_deg", m.stereo_bearing_mean_error_deg);
  Put(out, "", "stereo_bearing_rmse_deg", m.stereo_bearing_rmse_deg);
  Put(out, "", "stereo_bearing_within_2sigma_frac", m.stereo_bearing_within_2sigma_frac);
}

void AddMetrics(const OccupancyMetrics& m, std::string_view prefix, MetricMap* out) {
  Put(out, prefix, "occupied_precision", m.precision);
  Put(out, prefix, "occupied_recall", m.recall);
}

void AddMetrics(const DoubledWallMetrics& m, std::string_view prefix, MetricMap* out) {
  Put(out, prefix, "doubled_wall", m.doubled_wall_frac);
}

}  // namespace salsa::harness
