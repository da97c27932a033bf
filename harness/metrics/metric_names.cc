#include "harness/metrics/metric_names.h"

#include <algorithm>

namespace salsa::harness {

const std::vector<std::string>& KnownMetricNames() {
  static const std::vector<std::string> kNames = {
      // SLAM trajectory against truth (trajectory_metrics.h).
      "final_position_error_m",
      "final_heading_error_deg",
      "ate_rmse_m",
      "ate_aligned_rmse_m",
      "rpe_trans_per_m",
      "max_position_error_m",
      // Dead-reckoned odometry against truth, the baseline SLAM must beat.
      "odometry_ate_rmse_m",
      "odometry_ate_aligned_rmse_m",
      "odometry_rpe_trans_per_m",
      "odometry_final_position_error_m",
      "odometry_final_heading_error_deg",
      "odometry_max_position_error_m",
      // The RTS-smoothed trajectory (the one the smoothed map is built from).
      "smoothed_ate_rmse_m",
      "smoothed_ate_aligned_rmse_m",
      "smoothed_rpe_trans_per_m",
      "smoothed_final_position_error_m",
      "smoothed_final_heading_error_deg",
      "smoothed_max_position_error_m",
      // The filter's estimate of the odometry's systematic errors at the end of the
      // run (slam.ekf.estimate_odometry_bias; nan when off): compare with the
      // scenario's odometry.scale_error and odometry.heading_drift_rad_per_m.
      "estimated_scale_error",
      "estimated_heading_drift_rad_per_m",
      // Landmarks (landmark_metrics.h).
      "landmarks_mapped",
      "objects_mapped",
      "duplicate_landmarks",
      "false_landmarks",
      "landmark_rmse_m",
      "loop_closures",
      // Data association (association_metrics.h).
      "correct_associations",
      "association_errors",
      "unassociated_observations",
      // Detection (detection_metrics.h).
      "detection_precision",
      "detection_recall",
      "features_per_frame",
      // Stereo measurements (stereo_metrics.h).
      "stereo_range_mean_error_m",
      "stereo_range_rmse_m",
      "stereo_range_within_2sigma_frac",
      "stereo_bearing_mean_error_deg",
      "stereo_bearing_rmse_deg",
      "stereo_bearing_within_2sigma_frac",
      // Occupancy maps (map_metrics.h).
      "map_occupied_precision",
      "map_occupied_recall",
      "smoothed_map_occupied_precision",
      "smoothed_map_occupied_recall",
      "odometry_map_occupied_precision",
      "odometry_map_occupied_recall",
      "map_doubled_wall",
      "smoothed_map_doubled_wall",
      "odometry_map_doubled_wall",
      // Filter consistency (consistency.h).
      "nees_pose_mean",
      "nees_pose_in_bounds_frac",
      // Timing.
      "real_time_factor",
  };
  return kNames;
}

bool IsKnownMetric(std::string_view name) {
  const auto& names = KnownMetricNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<std::string>& TimingMetricNames() {
  static const std::vector<std::string> kNames = {"real_time_factor"};
  return kNames;
}

bool IsTimingMetric(std::string_view name) {
  const auto& names = TimingMetricNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace salsa::harness
