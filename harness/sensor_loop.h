// SensorLoop: drives a scenario's path tick by tick and says, per tick, the exact
// pose, the exact and the noisy odometry increment, and whether the camera and
// the laser fire (DriveOptions' tick rule). Shared by `record`, `run` and
// `detect-eval`, so every command sees the same streams for the same seed.
// The scenario's motion faults act here: a kidnap carries the robot along its
// path with no odometry; odometry spikes and wheel slip change the reading.
#pragma once

#include <cstdint>

#include "harness/metrics/fault_metrics.h"
#include "harness/scenario.h"
#include "sim/drive.h"
#include "sim/odometry.h"
#include "sim/pose.h"
#include "sim/random.h"

namespace salsa::harness {

struct Tick {
  std::int64_t index = 0;                // 0 is the start pose (no motion yet)
  double t_s = 0.0;                      // index / tick_hz
  sim::Pose2D truth_pose;                // exact pose at the end of the tick
  sim::OdometryReading truth_increment;  // exact motion during the tick (zero at tick 0)
  sim::OdometryReading odometry;         // what the encoders report (zero at tick 0)
  double distance_m = 0.0;               // truth path length so far
  bool camera = false;                   // a stereo frame is taken at this tick
  bool laser = false;                    // a laser scan is taken at this tick
  int camera_frame = -1;                 // running index of the frame, when camera
  bool kidnapped = false;                // a kidnap fault carried the robot before this tick
};

// The seeds of every noise stream a run draws from, for the report.
struct StreamSeeds {
  sim::OdometrySeeds odometry;
  std::uint64_t laser_range = 0;
  std::uint64_t fault_image_noise = 0;     // FaultInjector's image_noise draws
  std::uint64_t fault_laser_spurious = 0;  // FaultInjector's laser_spurious draws
};
StreamSeeds SeedsFor(std::uint64_t scenario_seed);

// The most drive ticks a run may take: 3 000 000 (16.7 h at 50 Hz). The
// constructor's dry run throws InputError beyond it.
inline constexpr std::int64_t kMaxTicks = 3'000'000;

class SensorLoop {
 public:
  explicit SensorLoop(const Scenario& scenario);

  // The ticks the scenario's drive takes (a dry run of the path, kidnaps
  // included), index 0 included, and the path's length (carried stretches included). InputError
  // beyond kMaxTicks; InterruptedError on Ctrl-C.
  static std::int64_t CountTicks(const Scenario& scenario, double* path_length_m = nullptr);

  // The next tick; false once the path is done (after the final tick).
  bool Next(Tick* tick);

  // Totals for progress displays (computed by a dry run of the drive).
  std::int64_t total_ticks() const { return total_ticks_; }
  int total_camera_frames() const { return total_frames_; }
  double path_length_m() const { return path_length_m_; }
  const StreamSeeds& seeds() const { return seeds_; }
  sim::GaussianStream& laser_noise() { return laser_noise_; }
  const MotionFaultCounts& motion_faults() const { return faults_; }

 private:
  const Scenario& scenario_;
  sim::PathDriver driver_;
  sim::OdometryNoise odometry_;
  StreamSeeds seeds_;
  sim::GaussianStream laser_noise_;
  long camera_every_ = 1, laser_every_ = 1;
  std::int64_t total_ticks_ = 0;
  int total_frames_ = 0;
  double path_length_m_ = 0.0;
  std::int64_t index_ = 0;
  MotionFaultCounts faults_;
  bool started_ = false;
  bool finished_ = false;
  int frames_ = 0;
};

}  // namespace salsa::harness
