// ScoreRun: every metric of report.json from what a run collected (each
// formula lives in its metrics/ header), plus the intermediate results the
// outputs need (labels, smoothed track, maps).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/slam/ekf_slam.h"
#include "harness/metrics/landmark_metrics.h"
#include "harness/metrics/trajectory_metrics.h"
#include "harness/run_data.h"
#include "sim/frame.h"

namespace salsa::harness {

struct RunScores {
  std::map<std::string, double> metrics;       // name -> value (NaN: undefined)
  std::map<int, std::string> landmark_labels;  // landmark id -> truth object
  LandmarkMetrics landmarks;
  std::vector<EstimatedLandmark> estimated_landmarks;
  std::vector<geometry::Pose2> smoothed;  // one per tick
  std::vector<Eigen::Matrix3d> smoothed_cov;
  TrajectoryMetrics slam, dead_reckoning, smoothed_metrics;
  cv::Mat truth_map, online_map, smoothed_map,
      dead_reckoning_map;  // map_server values, grid layout
};

RunScores ScoreRun(const std::vector<sim::FeatureObject>& feature_objects, const slam::EkfSlam& ekf,
                   const RunData& data);

}  // namespace salsa::harness
