// RunData: everything one `salsa run` collects while it drives the scenario —
// the tracks, the measurement logs, the grids, the scores that accumulate per
// frame, the loop-closure evidence and the stage timings. run_pipeline.h fills
// it; run_metrics.h scores it and run_outputs.h writes its files.
#pragma once

#include <opencv2/core.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/occupancy_grid.h"
#include "core/slam/ekf_slam.h"
#include "harness/io/csv_writer.h"
#include "harness/metrics/detection_metrics.h"
#include "harness/metrics/fault_metrics.h"
#include "harness/metrics/landmark_metrics.h"
#include "harness/metrics/stereo_metrics.h"
#include "sim/truth_grid.h"

namespace salsa::harness {

// One view of a landmark: the image and the feature's keypoints in it.
struct LandmarkView {
  int frame = -1;
  double t_s = 0.0;
  cv::Mat left_bgr;                     // shared, not copied
  std::vector<cv::KeyPoint> keypoints;  // the feature's SIFT keypoints
  cv::Mat descriptors;                  // CV_32F rows matching keypoints
};

struct LoopClosureEvidence {
  slam::LoopClosureEvent event;
  double t_s = 0.0;
  int camera_frame = -1;
  geometry::Pose2 truth_pose;  // the robot's true pose at the closing frame
  std::string truth_object;    // the object behind the closing observation
  LandmarkView first_view, closing_view;
};

// Milliseconds per stage summed over the run (report.json timing.stage_ms):
// detect_ms adds up the detector's own StageTimings::total_ms, the others the
// pipeline's clock around the simulator, the stereo matcher, the EKF and the grids.
struct StageTimes {
  double render_ms = 0, detect_ms = 0, stereo_ms = 0, ekf_ms = 0, grid_ms = 0;
  int frames = 0, scans = 0, predicts = 0;
};

struct StoredScan {
  std::vector<double> ranges_m;  // noisy, NaN = no return
  std::size_t track_index = 0;   // into the tracks: the tick it was taken at
};

struct RunData {
  // One sample per tick (index = tick): the pose after that tick's updates.
  std::vector<double> t_s, distance_m;
  std::vector<geometry::Pose2> truth, estimate, dead_reckoning;
  std::vector<Eigen::Matrix3d> estimate_cov;

  std::vector<OdometryRow> odometry_log;
  std::vector<ObservationRow> observation_log;
  std::vector<LabelledObservation> labelled;  // landmark id + truth object, per observation
  std::vector<StereoSample> stereo_samples;   // observations on a truth object

  std::vector<StoredScan> scans;
  double scan_angle_min_rad = 0, scan_angle_increment_rad = 0, scan_max_range_m = 0;
  mapping::GridOptions grid_options;  // the scenario's, on the truth grid's extent
  std::optional<mapping::OccupancyGrid> online_grid, dead_reckoning_grid;
  sim::TruthGrid truth_grid;

  DetectionAccumulator detection;
  std::vector<int> panel_frames;  // camera frames whose detection stages were written

  std::map<int, LandmarkView> first_views;  // landmark id -> the view that started it
  std::vector<LoopClosureEvidence> loop_closures;

  // Faults: what the scenario's faults did, and what the front end caught.
  FaultCounts faults;
  std::vector<ObjectMove> moves;                          // object_moved faults that fired
  std::vector<std::pair<double, double>> camera_outages;  // camera_dropout/frozen_frames [from, to)
  int repeated_frames_skipped = 0;  // frames the front end found identical to the last

  StageTimes times;
  double wall_s = 0.0;
  int threads = 2;  // the pipeline's threads (PipelineOptions::threads)
  int camera_frames = 0;
};

}  // namespace salsa::harness
