// The metric structs flattened into the name -> value map that thresholds are
// checked against and report.json carries, so every name is spelled in one
// place (and a test checks each is in KnownMetricNames()).
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "harness/metrics/association_metrics.h"
#include "harness/metrics/consistency.h"
#include "harness/metrics/detection_metrics.h"
#include "harness/metrics/landmark_metrics.h"
#include "harness/metrics/map_metrics.h"
#include "harness/metrics/stereo_metrics.h"
#include "harness/metrics/trajectory_metrics.h"

namespace salsa::harness {

using MetricMap = std::map<std::string, double>;

// prefix "" for the SLAM estimate, "odometry_" for dead reckoning:
// <prefix>ate_rmse_m, ate_aligned_rmse_m, rpe_trans_per_m,
// final_position_error_m, final_heading_error_deg, max_position_error_m.
void AddMetrics(const TrajectoryMetrics& m, std::string_view prefix, MetricMap* out);

// nees_pose_mean, nees_pose_in_bounds_frac, nees_pose_spikes.
void AddMetrics(const ConsistencyMetrics& m, MetricMap* out);

// landmarks_mapped, objects_mapped, duplicate_landmarks, false_landmarks, landmark_rmse_m.
void AddMetrics(const LandmarkMetrics& m, MetricMap* out);

// correct_associations, association_errors, unassociated_observations.
void AddMetrics(const AssociationMetrics& m, MetricMap* out);

// detection_precision, detection_recall, features_per_frame.
void AddMetrics(const DetectionMetrics& m, MetricMap* out);

// stereo_range_{mean_error_m, rmse_m, within_2sigma_frac},
// stereo_bearing_{mean_error_deg, rmse_deg, within_2sigma_frac}.
void AddMetrics(const StereoMetrics& m, MetricMap* out);

// prefix "map_", "smoothed_map_" or "odometry_map_":
// <prefix>occupied_precision, <prefix>occupied_recall.
void AddMetrics(const OccupancyMetrics& m, std::string_view prefix, MetricMap* out);

// <prefix>doubled_wall (the fraction), same prefixes.
void AddMetrics(const DoubledWallMetrics& m, std::string_view prefix, MetricMap* out);

}  // namespace salsa::harness
