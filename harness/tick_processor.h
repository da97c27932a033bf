// TickProcessor: the processing side of a run, the same whatever feeds it —
// the simulator (`salsa run`, run_pipeline.h) or a recorded dataset (`salsa
// replay`, replay_pipeline.h). Per tick, in tick order: predict with the
// odometry (and dead-reckon with the same increment); on camera ticks the
// frame step (core/pipeline/frame_step.h) detects, matches and measures, the
// filter updates, and truth scoring, panels, logs and loop-closure evidence
// consume its result beside it; on laser ticks both grids integrate the scan.
//
// Threads: DriveTicks calls `next` on the calling thread (which owns the GL
// context when the simulator renders, or decodes the recorded PNGs) and, with
// 2 threads, processes the ticks on a second thread, up to a few ticks behind;
// with 1 both on the calling thread. The processing only consumes what `next`
// produced and never feeds back, so the numbers are the same either way.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/pipeline/frame_step.h"
#include "core/slam/ekf_slam.h"
#include "harness/progress.h"
#include "harness/run_data.h"
#include "harness/run_pipeline.h"
#include "harness/scenario.h"
#include "harness/sensor_loop.h"
#include "sim/frame.h"
#include "sim/truth_grid.h"

namespace salsa::harness {

// What a source hands the processing for one tick.
struct TickEvent {
  Tick tick;
  std::optional<sim::StereoFrame> frame;  // on camera ticks that have a frame (not on a cache hit)
  std::optional<sim::LaserScan> scan;     // on laser ticks that have a scan
  // The feature objects where they now are, on a tick a fault moved one (the
  // processing keeps its own copy).
  std::optional<std::vector<sim::FeatureObject>> features_moved;
};

// The RunData every source starts from: the tracks empty, the online and
// dead-reckoning grids on `truth_grid`'s extent, the panel frames chosen.
RunData StartRunData(const Scenario& scenario, sim::TruthGrid truth_grid, int total_camera_frames,
                     const PipelineOptions& options);

class TickProcessor {
 public:
  TickProcessor(const Scenario& scenario, std::vector<sim::FeatureObject> features,
                const stereo::StereoRig& rig, slam::EkfSlam& ekf, RunData& data,
                const PipelineOptions& options, int total_frames);

  void Process(TickEvent& ev);
  void Finish() { progress_.Finish(); }

 private:
  void Predict(const Tick& t);
  void Camera(const Tick& t, const sim::StereoFrame& frame);
  void CameraFromCache(const Tick& t);
  // What follows the measurement, the same for a computed and a cached frame:
  // the filter's update, the logs, the landmark views and the loop closures.
  // `left` gives the frame's left image, for the views only.
  void Consume(const Tick& t, const pipeline::FrameMeasurement& measured,
               const std::vector<int>& truth_index, const std::function<cv::Mat()>& left);
  void Laser(sim::LaserScan& scan);

  const Scenario& sc_;
  std::vector<sim::FeatureObject> features_;  // as of the tick being processed
  slam::EkfSlam& ekf_;
  RunData& data_;
  const PipelineOptions& opt_;
  pipeline::FrameStep step_;
  geometry::Pose2 dead_reckoning_;
  Progress progress_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Calls `next` until it returns nullopt, handing each event to `processor` in
// order, on `threads` (1 or 2) threads as the header says; `queue_ticks` the
// most ticks `next` may run ahead. An exception on either side stops both and
// is rethrown here.
void DriveTicks(TickProcessor& processor, int threads, std::size_t queue_ticks,
                const std::function<std::optional<TickEvent>()>& next);

}  // namespace salsa::harness
