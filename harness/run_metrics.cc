#include "harness/run_metrics.h"

#include "harness/metrics/association_metrics.h"
#include "harness/metrics/consistency.h"
#include "harness/metrics/map_metrics.h"
#include "harness/metrics/stereo_metrics.h"
#include "harness/run_maps.h"
#include "harness/truth_images.h"

namespace salsa::harness {
namespace {

void PutTrajectory(std::map<std::string, double>& m, const std::string& prefix, const TrajectoryMetrics& t) {
  m[prefix + "final_position_error_m"] = t.final_position_error_m;
  m[prefix + "final_heading_error_deg"] = t.final_heading_error_deg;
  m[prefix + "ate_rmse_m"] = t.ate_rmse_m;
  m[prefix + "ate_aligned_rmse_m"] = t.ate_aligned_rmse_m;
  m[prefix + "rpe_trans_per_m"] = t.rpe_trans_per_m;
  m[prefix + "max_position_error_m"] = t.max_position_error_m;
}

void PutMap(std::map<std::string, double>& m, const std::string& prefix, const cv::Mat& built,
            const cv::Mat& truth_mask) {
  const cv::Mat mask = OccupiedMask(built);
  const OccupancyMetrics o = ComputeOccupancyMetrics(mask, truth_mask, 1);
  m[prefix + "map_occupied_precision"] = o.precision;
  m[prefix + "map_occupied_recall"] = o.recall;
  m[prefix + "map_doubled_wall"] = ComputeDoubledWall(mask, truth_mask).doubled_wall_frac;
}

}  // namespace

RunScores ScoreRun(const sim::World& world, const slam::EkfSlam& ekf, const RunData& data) {
  RunScores s;
  auto& m = s.metrics;

  s.slam = ComputeTrajectoryMetrics(data.truth, data.estimate);
  s.dead_reckoning = ComputeTrajectoryMetrics(data.truth, data.dead_reckoning);
  PutTrajectory(m, "", s.slam);
  PutTrajectory(m, "odometry_", s.dead_reckoning);

  const slam::PoseTrack smoothed = ekf.Smooth();
  s.smoothed = smoothed.poses;
  s.smoothed_cov = smoothed.covariances;
  if (s.smoothed.size() != data.truth.size()) {  // no smoother history: the filtered track
    s.smoothed = data.estimate;
    s.smoothed_cov = data.estimate_cov;
  }
  s.smoothed_metrics = ComputeTrajectoryMetrics(data.truth, s.smoothed);
  m["smoothed_ate_rmse_m"] = s.smoothed_metrics.ate_rmse_m;
  m["smoothed_max_position_error_m"] = s.smoothed_metrics.max_position_error_m;

  // Landmarks, labelled by the majority of their observations' truth objects.
  s.landmark_labels = MajorityLabels(data.labelled);
  std::map<std::string, Eigen::Vector2d> objects;
  for (const auto& f : world.features()) objects[f.body_name] = f.position_world.head<2>();
  for (const auto& l : ekf.landmarks()) {
    EstimatedLandmark e{l.id, l.position_m.x(), l.position_m.y(), l.covariance, std::string(kNoObject)};
    if (auto it = s.landmark_labels.find(l.id); it != s.landmark_labels.end()) e.truth_object = it->second;
    s.estimated_landmarks.push_back(e);
  }
  s.landmarks = ComputeLandmarkMetrics(s.estimated_landmarks, objects);
  m["landmarks_mapped"] = s.landmarks.landmarks_mapped;
  m["objects_mapped"] = s.landmarks.objects_mapped;
  m["duplicate_landmarks"] = s.landmarks.duplicate_landmarks;
  m["false_landmarks"] = s.landmarks.false_landmarks;
  m["landmark_rmse_m"] = s.landmarks.landmark_rmse_m;

  const AssociationMetrics a = ComputeAssociationMetrics(data.labelled, s.landmark_labels);
  m["correct_associations"] = a.correct_associations;
  m["association_errors"] = a.association_errors;
  m["unassociated_observations"] = a.unassociated_observations;
  m["loop_closures"] = static_cast<double>(data.loop_closures.size());

  const DetectionMetrics d = data.detection.Result();
  m["detection_precision"] = d.detection_precision;
  m["detection_recall"] = d.detection_recall;
  m["features_per_frame"] = d.features_per_frame;

  const StereoMetrics st = ComputeStereoMetrics(data.stereo_samples);
  m["stereo_range_mean_error_m"] = st.stereo_range_mean_error_m;
  m["stereo_range_rmse_m"] = st.stereo_range_rmse_m;
  m["stereo_range_within_2sigma_frac"] = st.stereo_range_within_2sigma_frac;
  m["stereo_bearing_mean_error_deg"] = st.stereo_bearing_mean_error_deg;
  m["stereo_bearing_rmse_deg"] = st.stereo_bearing_rmse_deg;
  m["stereo_bearing_within_2sigma_frac"] = st.stereo_bearing_within_2sigma_frac;

  // Maps, all on the truth grid's cells.
  s.truth_map = TruthGridImage(data.truth_grid);
  const cv::Mat truth_mask = OccupiedMask(s.truth_map);
  s.online_map = SampleOnTruthGeometry(*data.online_grid, data.truth_grid);
  s.dead_reckoning_map = SampleOnTruthGeometry(*data.dead_reckoning_grid, data.truth_grid);
  s.smoothed_map =
      SampleOnTruthGeometry(RebuildGrid(data, data.grid_options, s.smoothed), data.truth_grid);
  PutMap(m, "", s.online_map, truth_mask);
  PutMap(m, "smoothed_", s.smoothed_map, truth_mask);
  PutMap(m, "odometry_", s.dead_reckoning_map, truth_mask);

  // Consistency, from tick 1 (the start pose is known exactly: zero covariance).
  if (data.truth.size() > 1) {
    const std::vector<geometry::Pose2> truth(data.truth.begin() + 1, data.truth.end());
    const std::vector<geometry::Pose2> est(data.estimate.begin() + 1, data.estimate.end());
    const std::vector<Eigen::Matrix3d> cov(data.estimate_cov.begin() + 1, data.estimate_cov.end());
    const ConsistencyMetrics c = ComputeConsistency(truth, est, cov);
    m["nees_pose_mean"] = c.nees_pose_mean;
    m["nees_pose_in_bounds_frac"] = c.nees_pose_in_bounds_frac;
  } else {
    m["nees_pose_mean"] = m["nees_pose_in_bounds_frac"] = std::nan("");
  }
  const double simulated_s = data.t_s.empty() ? 0.0 : data.t_s.back();
  m["real_time_factor"] = data.wall_s > 0 ? simulated_s / data.wall_s : std::nan("");
  return s;
}

}  // namespace salsa::harness
