// TickProcessor: the processing side of a run, the same whatever feeds it —
// the simulator (`salsa run`, run_pipeline.h) or a recorded dataset (`salsa
// replay`, replay_pipeline.h). Per tick, in tick order: predict with the
// odometry (and dead-reckon with the same increment); on camera ticks the
// frame step (core/pipeline/frame_step.h) detects, matches and measures, the
// filter updates, and truth scoring, panels, logs and loop-closure evidence
// consume its result beside it; on laser ticks both grids integrate the scan.
//
// A tick goes through three calls: Arrive (in tick order: is the pair a
// frozen camera's repeat), Measure (the frame step's measurement and the
// frame's truth scoring: the expensive part, which depends on nothing but the
// pair, so frames k and k+1 may be measured at once on different threads) and
// Process (in tick order: the filter, grids, logs).
//
// Threads: DriveTicks calls `next` and Arrive on the calling thread (which
// owns the GL context when the simulator renders, or decodes the recorded
// PNGs). With 2 threads, each tick with a frame is handed as it arrives to one
// of two measuring threads, so frames k and k+1 are measured at once while
// `next` renders frame k+2, and a processing thread takes every tick in order,
// waiting for its frame's measurement, and Processes it (four threads kept on
// two cores). With 1 all on the calling thread, one tick after the other.
// The processing only consumes what `next` produced and never feeds back, and
// Process runs strictly in tick order, so the numbers are the same either way.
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

// The processor's own part of a camera tick with a frame: Arrive and Measure
// fill it, Process consumes it.
struct FrameWork {
  bool panel = false;                   // its detection stages are written
  pipeline::FrameMeasurement measured;  // `repeated` from Arrive, the rest from Measure
  saliency::DetectionDebug debug;       // filled on panel frames
  DetectionMetrics scored;              // the frame's detection scored on its own
  std::vector<int> truth_index;         // per observation, the object behind it (-1: none)
};

// What a source hands the processing for one tick.
struct TickEvent {
  Tick tick;
  std::optional<sim::StereoFrame> frame;  // on camera ticks that have a frame (not on a cache hit)
  std::optional<sim::LaserScan> scan;     // on laser ticks that have a scan
  // The feature objects where they now are, on a tick a fault moved one (the
  // processing keeps its own copy).
  std::optional<std::vector<sim::FeatureObject>> features_moved;
  std::optional<FrameWork> work;  // the processor's (TickProcessor::Arrive)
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

  // In tick order, as the source hands the ticks over: the repeat check.
  void Arrive(TickEvent& ev);
  // On any thread, several ticks at once, each after its Arrive: the frame's
  // measurement and truth scoring (nothing for a tick without a frame).
  void Measure(TickEvent& ev) const;
  // In tick order, each after its Measure: everything else.
  void Process(TickEvent& ev);
  void Finish() { progress_.Finish(); }

 private:
  // A camera tick served by the front-end cache: nothing to measure.
  bool FromCache(const Tick& t) const;
  void Predict(const Tick& t);
  void Camera(const Tick& t, const sim::StereoFrame& frame, FrameWork& work);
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
  const std::vector<int> panel_frames_;       // data.panel_frames, read by Arrive
  const DetectionOptions detection_options_;  // data.detection's, read by Measure
  pipeline::FrameStep step_;
  geometry::Pose2 dead_reckoning_;
  Progress progress_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Calls `next` until it returns nullopt, handing each event to `processor`
// (Arrive, Measure, Process) on `threads` (1 or 2) threads as the header says;
// `queue_ticks` the most ticks `next` may run ahead of the workers. An
// exception on any thread stops them all and is rethrown here.
void DriveTicks(TickProcessor& processor, int threads, std::size_t queue_ticks,
                const std::function<std::optional<TickEvent>()>& next);

}  // namespace salsa::harness
