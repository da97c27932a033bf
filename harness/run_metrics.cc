#include "harness/run_metrics.h"

#include <cmath>

#include "harness/metrics/association_metrics.h"
#include "harness/metrics/consistency.h"
#include "harness/metrics/fault_metrics.h"
#include "harness/metrics/map_metrics.h"
#include "harness/metrics/metric_map.h"
#include "harness/metrics/stereo_metrics.h"
#include "harness/run_maps.h"
#include "harness/truth_images.h"

namespace salsa::harness {
namespace {

void PutMap(MetricMap& m, const std::string& prefix, const cv::Mat& built,
            const cv::Mat& truth_mask) {
  const cv::Mat mask = OccupiedMask(built);
  AddMetrics(ComputeOccupancyMetrics(mask, truth_mask, 1), prefix, &m);
  AddMetrics(ComputeDoubledWall(mask, truth_mask), prefix, &m);
}

}  // namespace

RunScores ScoreRun(const std::vector<sim::FeatureObject>& feature_objects, const slam::EkfSlam& ekf,
                   const RunData& data) {
  RunScores s;
  auto& m = s.metrics;

  s.slam = ComputeTrajectoryMetrics(data.truth, data.estimate);
  s.dead_reckoning = ComputeTrajectoryMetrics(data.truth, data.dead_reckoning);
  AddMetrics(s.slam, "", &m);
  AddMetrics(s.dead_reckoning, "odometry_", &m);
  m["odometry_final_error_ratio"] =
      s.dead_reckoning.final_position_error_m / s.slam.final_position_error_m;

  const slam::PoseTrack smoothed = ekf.Smooth();
  s.smoothed = smoothed.poses;
  s.smoothed_cov = smoothed.covariances;
  if (s.smoothed.size() != data.truth.size()) {  // no smoother history: the filtered track
    s.smoothed = data.estimate;
    s.smoothed_cov = data.estimate_cov;
  }
  s.smoothed_metrics = ComputeTrajectoryMetrics(data.truth, s.smoothed);
  AddMetrics(s.smoothed_metrics, "smoothed_", &m);

  const bool biased = ekf.state().estimates_odometry_bias();
  m["estimated_scale_error"] = biased ? ekf.state().odometry_bias()(0) : std::nan("");
  m["estimated_heading_drift_rad_per_m"] = biased ? ekf.state().odometry_bias()(1) : std::nan("");

  // Landmarks, labelled by the majority of their observations' truth objects.
  s.landmark_labels = MajorityLabels(data.labelled);
  std::map<std::string, Eigen::Vector2d> objects;
  for (const auto& f : feature_objects) objects[f.body_name] = f.position_world.head<2>();
  for (const auto& l : ekf.landmarks()) {
    EstimatedLandmark e{l.id, l.position_m.x(), l.position_m.y(), l.covariance,
                        std::string(kNoObject)};
    if (auto it = s.landmark_labels.find(l.id); it != s.landmark_labels.end())
      e.truth_object = it->second;
    s.estimated_landmarks.push_back(e);
  }
  s.landmarks = ComputeLandmarkMetrics(s.estimated_landmarks, objects);
  AddMetrics(s.landmarks, &m);
  AddMetrics(ComputeAssociationMetrics(data.labelled, s.landmark_labels), &m);
  m["loop_closures"] = static_cast<double>(data.loop_closures.size());
  int wrong_closures = 0;
  for (const auto& lc : data.loop_closures) {
    const auto it = s.landmark_labels.find(lc.event.landmark_id);
    if (it == s.landmark_labels.end() || it->second != lc.truth_object) ++wrong_closures;
  }
  m["wrong_loop_closures"] = wrong_closures;
  m["twin_confusions"] = TwinConfusions(data.labelled, s.landmark_labels);
  AddMetrics(data.detection.Result(), &m);
  AddMetrics(ComputeStereoMetrics(data.stereo_samples), &m);

  // Maps, all on the truth grid's cells.
  s.truth_map = TruthGridImage(data.truth_grid);
  const cv::Mat truth_mask = OccupiedMask(s.truth_map);
  s.online_map = SampleOnTruthGeometry(*data.online_grid, data.truth_grid);
  s.dead_reckoning_map = SampleOnTruthGeometry(*data.dead_reckoning_grid, data.truth_grid);
  s.smoothed_map =
      SampleOnTruthGeometry(RebuildGrid(data, data.grid_options, s.smoothed), data.truth_grid);
  PutMap(m, "map_", s.online_map, truth_mask);
  PutMap(m, "smoothed_map_", s.smoothed_map, truth_mask);
  PutMap(m, "odometry_map_", s.dead_reckoning_map, truth_mask);

  // Consistency, from tick 1 (the start pose is known exactly: zero covariance).
  if (data.truth.size() > 1) {
    const std::vector<geometry::Pose2> truth(data.truth.begin() + 1, data.truth.end());
    const std::vector<geometry::Pose2> est(data.estimate.begin() + 1, data.estimate.end());
    const std::vector<Eigen::Matrix3d> cov(data.estimate_cov.begin() + 1, data.estimate_cov.end());
    const ConsistencyMetrics c = ComputeConsistency(truth, est, cov);
    AddMetrics(c, &m);
    m["nees_pose_first_spike_s"] = c.first_spike >= 0 ? data.t_s[c.first_spike + 1] : std::nan("");
  } else {
    m["nees_pose_mean"] = m["nees_pose_in_bounds_frac"] = std::nan("");
    m["nees_pose_spikes"] = 0;
    m["nees_pose_first_spike_s"] = std::nan("");
  }

  // Faults: what they did, and how the run took them.
  AddMetrics(data.faults, &m);
  m["repeated_frames_skipped"] = data.repeated_frames_skipped;
  m["outage_pose_sigma_growth_m"] =
      OutageSigmaGrowth(data.t_s, data.estimate_cov, data.camera_outages);
  std::map<int, int> first_frame;
  for (const auto& [id, view] : data.first_views) first_frame[id] = view.frame;
  std::vector<ObservationOfObject> seen;
  for (const auto& o : data.observation_log)
    seen.push_back({o.frame, o.truth_object, o.decision == "associated", o.landmark_id});
  AddMetrics(ComputeMovedObjectMetrics(seen, first_frame, data.moves), &m);
  return s;
}

}  // namespace salsa::harness
