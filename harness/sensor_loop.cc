#include "harness/sensor_loop.h"

#include <cassert>

namespace salsa::harness {

StreamSeeds SeedsFor(std::uint64_t scenario_seed) {
  return {sim::OdometrySeeds::FromScenarioSeed(scenario_seed),
          sim::DeriveSeed(scenario_seed, "laser.range")};
}

SensorLoop::SensorLoop(const Scenario& scenario)
    : scenario_(scenario),
      driver_(scenario.robot.start, scenario.path, scenario.drive),
      odometry_(scenario.odometry, SeedsFor(scenario.seed).odometry),
      seeds_(SeedsFor(scenario.seed)),
      laser_noise_(seeds_.laser_range) {
  camera_every_ = *sim::TicksPerSample(scenario.drive.tick_hz, scenario.camera.rate_hz);
  laser_every_ = *sim::TicksPerSample(scenario.drive.tick_hz, scenario.laser.rate_hz);
  sim::PathDriver dry(scenario.robot.start, scenario.path, scenario.drive);
  while (!dry.Done()) dry.Step();
  total_ticks_ = dry.tick() + 1;
  total_frames_ = static_cast<int>((total_ticks_ - 1) / camera_every_) + 1;
  path_length_m_ = dry.distance_travelled_m();
}

bool SensorLoop::Next(Tick* tick) {
  if (finished_) return false;
  Tick t;
  if (!started_) {
    started_ = true;
    t.index = 0;
    t.truth_pose = driver_.pose();
  } else {
    if (driver_.Done()) {
      finished_ = true;
      return false;
    }
    const sim::Pose2D before = driver_.pose();
    t.truth_pose = driver_.Step();
    t.index = driver_.tick();
    t.truth_increment = sim::IncrementBetween(before, t.truth_pose);
    t.odometry = odometry_.Corrupt(t.truth_increment);
  }
  t.t_s = t.index / scenario_.drive.tick_hz;
  t.distance_m = driver_.distance_travelled_m();
  t.camera = t.index % camera_every_ == 0;
  t.laser = t.index % laser_every_ == 0;
  if (t.camera) t.camera_frame = frames_++;
  *tick = t;
  return true;
}

}  // namespace salsa::harness
