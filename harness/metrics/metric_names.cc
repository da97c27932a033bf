#include "harness/metrics/metric_names.h"

#include <algorithm>

namespace salsa::harness {

const std::vector<MetricInfo>& KnownMetrics() {
  static const std::vector<MetricInfo> kMetrics = {
      // SLAM trajectory against truth (trajectory_metrics.h).
      {"final_position_error_m",
       "SLAM: distance between estimated and true position at the end of the path"},
      {"final_heading_error_deg", "SLAM: |estimated - true heading| at the end of the path"},
      {"ate_rmse_m", "SLAM: RMS position error over the whole run (filtered track, no alignment)"},
      {"ate_aligned_rmse_m", "SLAM: ATE after the best rigid 2-D alignment of estimate to truth"},
      {"rpe_trans_per_m", "SLAM: mean translation drift per metre travelled (1 m windows)"},
      {"max_position_error_m", "SLAM: largest position error at any time"},
      // Dead-reckoned odometry against truth, the baseline SLAM must beat.
      {"odometry_ate_rmse_m", "dead reckoning (odometry only): RMS position error"},
      {"odometry_ate_aligned_rmse_m", "dead reckoning: ATE after rigid alignment"},
      {"odometry_rpe_trans_per_m", "dead reckoning: translation drift per metre"},
      {"odometry_final_position_error_m", "dead reckoning: position error at the end of the path"},
      {"odometry_final_heading_error_deg", "dead reckoning: heading error at the end of the path"},
      {"odometry_max_position_error_m", "dead reckoning: largest position error"},
      {"odometry_final_error_ratio",
       "dead reckoning's final position error over SLAM's (how many times better)"},
      // The RTS-smoothed trajectory (the one the smoothed map is built from).
      {"smoothed_ate_rmse_m", "RTS-smoothed track: RMS position error"},
      {"smoothed_ate_aligned_rmse_m", "smoothed track: ATE after rigid alignment"},
      {"smoothed_rpe_trans_per_m", "smoothed track: translation drift per metre"},
      {"smoothed_final_position_error_m", "smoothed track: position error at the end"},
      {"smoothed_final_heading_error_deg", "smoothed track: heading error at the end"},
      {"smoothed_max_position_error_m", "smoothed track: largest position error"},
      // The filter's estimate of the odometry's systematic errors at the end of the
      // run (slam.ekf.estimate_odometry_bias; nan when off): compare with the
      // scenario's odometry.scale_error and odometry.heading_drift_rad_per_m.
      {"estimated_scale_error",
       "the filter's final estimate of the odometry scale error (nan when not estimated)"},
      {"estimated_heading_drift_rad_per_m",
       "the filter's final estimate of the odometry heading drift (nan when not estimated)"},
      // Landmarks (landmark_metrics.h).
      {"landmarks_mapped", "landmarks in the final map"},
      {"objects_mapped", "distinct true feature objects at least one landmark stands for"},
      {"duplicate_landmarks", "extra landmarks for an object already mapped"},
      {"false_landmarks", "landmarks whose observations were mostly on no feature object"},
      {"landmark_rmse_m",
       "RMS distance of landmarks from their true objects (false landmarks excluded)"},
      {"object_landmark_rmse_m",
       "RMS distance of each mapped object's first landmark from it (duplicates excluded)"},
      {"false_landmark_frac", "false landmarks over landmarks mapped"},
      {"duplicate_landmark_frac", "duplicate landmarks over landmarks mapped"},
      {"loop_closures",
       "re-associations with a landmark last seen long ago (slam.loop_min_travel_m)"},
      // Data association (association_metrics.h).
      {"correct_associations", "observations associated with the landmark of the object they saw"},
      {"association_errors",
       "observations associated with a landmark that stands for another object"},
      {"association_error_frac", "association errors over associations (correct + errors)"},
      {"unassociated_observations", "observations the filter did not use (gated out or ambiguous)"},
      {"wrong_loop_closures",
       "loop closures whose closing observation lies on another object than the landmark's"},
      {"twin_confusions", "observations of feature_<x>_twin on feature_<x>'s landmark, or back"},
      // Detection (detection_metrics.h).
      {"detection_precision", "share of detected features lying on a true feature object"},
      {"detection_recall",
       "share of visible feature objects (large enough, mostly in view) detected"},
      {"features_per_frame", "detected salient features per camera frame"},
      // Stereo measurements (stereo_metrics.h).
      {"stereo_range_mean_error_m",
       "stereo: mean signed range error (bias) against the true object"},
      {"stereo_range_rmse_m", "stereo: RMS range error"},
      {"stereo_range_within_2sigma_frac",
       "stereo: share of range errors inside the measurement's 2 sigma"},
      {"stereo_bearing_mean_error_deg", "stereo: mean signed bearing error (bias)"},
      {"stereo_bearing_rmse_deg", "stereo: RMS bearing error"},
      {"stereo_bearing_within_2sigma_frac", "stereo: share of bearing errors inside 2 sigma"},
      // Occupancy maps (map_metrics.h).
      {"map_occupied_precision",
       "online grid: share of occupied cells within a cell of a true wall"},
      {"map_occupied_recall",
       "online grid: share of true wall cells with an occupied cell within one cell"},
      {"smoothed_map_occupied_precision",
       "grid rebuilt on the smoothed track: occupied-cell precision"},
      {"smoothed_map_occupied_recall", "grid rebuilt on the smoothed track: occupied-cell recall"},
      {"odometry_map_occupied_precision", "grid built on dead reckoning: occupied-cell precision"},
      {"odometry_map_occupied_recall", "grid built on dead reckoning: occupied-cell recall"},
      {"map_doubled_wall",
       "online grid: share of wall cells drawn a second time beside the true wall"},
      {"smoothed_map_doubled_wall", "smoothed grid: share of wall cells drawn twice"},
      {"odometry_map_doubled_wall", "dead-reckoning grid: share of wall cells drawn twice"},
      // Filter consistency (consistency.h).
      {"nees_pose_mean", "mean pose NEES (normalised estimation error squared); 3 when consistent"},
      {"nees_pose_in_bounds_frac",
       "share of steps whose pose NEES is inside its 95 % chi-square bounds"},
      {"nees_pose_spikes", "steps with pose NEES above chi-square's 99.9 % quantile (16.27)"},
      {"nees_pose_first_spike_s", "time of the first NEES spike (nan when none)"},
      // Faults (the scenario's faults: list) and how the run took them (fault_metrics.h).
      {"fault_frames_dropped", "faults: camera frames camera_dropout withheld"},
      {"fault_frames_frozen", "faults: camera frames frozen_frames replaced by the held frame"},
      {"fault_scans_dropped", "faults: laser scans laser_dropout withheld"},
      {"fault_spurious_returns", "faults: laser beams laser_spurious replaced by a short return"},
      {"fault_noisy_frames", "faults: frames image_noise was added to"},
      {"fault_blurred_frames", "faults: frames image_blur blurred"},
      {"fault_dimmed_frames", "faults: frames rendered with the lights scaled by light_dim"},
      {"fault_objects_moved", "faults: object_moved faults that fired"},
      {"fault_kidnaps", "faults: kidnaps that carried the robot"},
      {"fault_odometry_spikes", "faults: odometry readings a spike was added to"},
      {"fault_slip_ticks", "faults: odometry readings wheel_slip scaled"},
      {"repeated_frames_skipped",
       "stereo pairs identical to the last one (a frozen camera), skipped"},
      {"outage_pose_sigma_growth_m",
       "growth of the position sigma over a camera outage (the largest; nan without one)"},
      {"moved_object_observations", "observations of an object after object_moved moved it"},
      {"moved_object_stale_associations",
       "of those, associated with a landmark started before the move"},
  };
  return kMetrics;
}

const std::vector<std::string>& KnownMetricNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const auto& m : KnownMetrics()) names.push_back(m.name);
    return names;
  }();
  return kNames;
}

bool IsKnownMetric(std::string_view name) {
  const auto& names = KnownMetricNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool MetricHigherIsBetter(std::string_view name) {
  static const std::vector<std::string_view> kHigher = {"objects_mapped",
                                                        "odometry_final_error_ratio",
                                                        "loop_closures",
                                                        "correct_associations",
                                                        "detection_precision",
                                                        "detection_recall",
                                                        "features_per_frame",
                                                        "stereo_range_within_2sigma_frac",
                                                        "stereo_bearing_within_2sigma_frac",
                                                        "map_occupied_precision",
                                                        "map_occupied_recall",
                                                        "smoothed_map_occupied_precision",
                                                        "smoothed_map_occupied_recall",
                                                        "odometry_map_occupied_precision",
                                                        "odometry_map_occupied_recall",
                                                        "nees_pose_in_bounds_frac",
                                                        "timing.real_time_factor"};
  return std::find(kHigher.begin(), kHigher.end(), name) != kHigher.end();
}

const std::vector<MetricInfo>& TimingMetrics() {
  static const std::vector<MetricInfo> kTiming = {
      {"timing.real_time_factor", "simulated seconds per wall-clock second (varies between runs)"},
  };
  return kTiming;
}

bool IsTimingMetric(std::string_view name) {
  for (const auto& m : TimingMetrics()) {
    if (m.name == name || std::string_view(m.name).substr(kTimingMetricPrefix.size()) == name)
      return true;
  }
  return false;
}

std::string ThresholdMetricName(std::string_view name) {
  const bool bare = IsTimingMetric(name) && !name.starts_with(kTimingMetricPrefix);
  return bare ? std::string(kTimingMetricPrefix) + std::string(name) : std::string(name);
}

}  // namespace salsa::harness
