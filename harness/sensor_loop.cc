#include "harness/sensor_loop.h"

#include <fmt/format.h>

#include <cassert>
#include <cmath>

#include "core/geometry/angles.h"
#include "harness/errors.h"
#include "harness/interrupt.h"

namespace salsa::harness {
namespace {

// A kidnap firing at tick `index` carries the robot, in no time, to where its
// path takes it carried_s later (no wheel turns, so no odometry). True when one did.
bool CarryIfKidnapped(sim::PathDriver& driver, std::int64_t index, const Scenario& sc) {
  bool carried = false;
  for (const auto& f : sc.faults) {
    if (f.type != FaultType::kKidnap || f.FiringTick(sc.drive.tick_hz) != index) continue;
    const auto steps = static_cast<std::int64_t>(std::llround(f.carried_s * sc.drive.tick_hz));
    for (std::int64_t k = 0; k < steps && !driver.Done(); ++k) driver.Step();
    carried = true;
  }
  return carried;
}

}  // namespace

StreamSeeds SeedsFor(std::uint64_t scenario_seed) {
  return {sim::OdometrySeeds::FromScenarioSeed(scenario_seed),
          sim::DeriveSeed(scenario_seed, "laser.range"),
          sim::DeriveSeed(scenario_seed, "fault.image_noise"),
          sim::DeriveSeed(scenario_seed, "fault.laser_spurious")};
}

std::int64_t SensorLoop::CountTicks(const Scenario& scenario, double* path_length_m) {
  // The dry run is bounded (and stops on Ctrl-C): a vanishing speed or turn
  // rate would make it endless and the run's logs unbounded.
  sim::PathDriver dry(scenario.robot.start, scenario.path, scenario.drive);
  std::int64_t index = 0;
  while (!dry.Done()) {
    CarryIfKidnapped(dry, ++index, scenario);
    dry.Step();
    if (index % 65536 == 0) ThrowIfInterrupted();
    if (index > kMaxTicks) {
      throw InputError(fmt::format(
          "{}: driving the path at drive.speed_mps = {} and drive.turn_rate_dps = {} takes more "
          "than {} ticks "
          "of drive.tick_hz = {} ({:.0f} s); the limit keeps a run's logs bounded",
          scenario.file.string(), scenario.drive.speed_mps, scenario.drive.turn_rate_dps, kMaxTicks,
          scenario.drive.tick_hz, kMaxTicks / scenario.drive.tick_hz));
    }
  }
  if (path_length_m) *path_length_m = dry.distance_travelled_m();
  return index + 1;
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
    t.index = ++index_;
    t.kidnapped = CarryIfKidnapped(driver_, t.index, scenario_);
    if (t.kidnapped) ++faults_.kidnaps;
    const sim::Pose2D wheels_from = driver_.pose();  // where the wheels start turning
    t.truth_pose = driver_.Step();
    t.truth_increment = sim::IncrementBetween(before, t.truth_pose);
    t.odometry = odometry_.Corrupt(sim::IncrementBetween(wheels_from, t.truth_pose));
    const double t_s = t.index / scenario_.drive.tick_hz;
    for (const auto& f : scenario_.faults) {
      if (f.type == FaultType::kWheelSlip && f.ActiveAt(t_s)) {
        t.odometry.dtrans_m *= f.factor;
        ++faults_.slip_ticks;
      } else if (f.type == FaultType::kOdometrySpike &&
                 f.FiringTick(scenario_.drive.tick_hz) == t.index) {
        t.odometry.dtrans_m += f.dtrans_m;
        t.odometry.drot1_rad += geometry::DegToRad(f.drot_deg);
        ++faults_.odometry_spikes;
      }
    }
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
