#include "harness/sensor_loop.h"

#include <fmt/format.h>

#include <cassert>

#include "harness/errors.h"
#include "harness/interrupt.h"

namespace salsa::harness {

StreamSeeds SeedsFor(std::uint64_t scenario_seed) {
  return {sim::OdometrySeeds::FromScenarioSeed(scenario_seed),
          sim::DeriveSeed(scenario_seed, "laser.range")};
}

std::int64_t SensorLoop::CountTicks(const Scenario& scenario, double* path_length_m) {
  // The dry run is bounded (and stops on Ctrl-C): a vanishing speed or turn
  // rate would make it endless and the run's logs unbounded.
  sim::PathDriver dry(scenario.robot.start, scenario.path, scenario.drive);
  while (!dry.Done()) {
    dry.Step();
    if (dry.tick() % 65536 == 0) ThrowIfInterrupted();
    if (dry.tick() > kMaxTicks) {
      throw InputError(fmt::format(
          "{}: driving the path at drive.speed_mps = {} and drive.turn_rate_dps = {} takes more "
          "than {} ticks "
          "of drive.tick_hz = {} ({:.0f} s); the limit keeps a run's logs bounded",
          scenario.file.string(), scenario.drive.speed_mps, scenario.drive.turn_rate_dps, kMaxTicks,
          scenario.drive.tick_hz, kMaxTicks / scenario.drive.tick_hz));
    }
  }
  if (path_length_m) *path_length_m = dry.distance_travelled_m();
  return dry.tick() + 1;
}

SensorLoop::SensorLoop(const Scenario& scenario)
    : scenario_(scenario),
      driver_(scenario.robot.start, scenario.path, scenario.drive),
      odometry_(scenario.odometry, SeedsFor(scenario.seed).odometry),
      seeds_(SeedsFor(scenario.seed)),
      laser_noise_(seeds_.laser_range) {
  camera_every_ = *sim::TicksPerSample(scenario.drive.tick_hz, scenario.camera.rate_hz);
  laser_every_ = *sim::TicksPerSample(scenario.drive.tick_hz, scenario.laser.rate_hz);
  total_ticks_ = CountTicks(scenario, &path_length_m_);
  total_frames_ = static_cast<int>((total_ticks_ - 1) / camera_every_) + 1;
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
