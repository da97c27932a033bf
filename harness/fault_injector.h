// FaultInjector: the sensor and world faults of a scenario (fault_spec.h),
// applied between the simulator and whatever consumes its streams (`run`,
// `record`, `detect-eval`). Motion faults (kidnap, odometry spikes, wheel
// slip) act in SensorLoop. Every random draw comes from a stream seeded from
// the scenario's seed ("fault.image_noise", "fault.laser_spurious"), drawn in
// tick order on the simulation thread: same scenario, same seed, same faults.
#pragma once

#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/metrics/fault_metrics.h"
#include "harness/scenario.h"
#include "harness/sensor_loop.h"
#include "sim/frame.h"
#include "sim/world.h"

namespace salsa::harness {

// The scenario's faults against its world and drive: an object_moved body
// must be one of the scene's feature_ bodies, and every fault must start
// before the run ends (duration_s), else it would never act. InputError naming
// the fault.
void ValidateFaultsInWorld(const Scenario& scenario, const sim::World& world, double duration_s);

class FaultInjector {
 public:
  explicit FaultInjector(const Scenario& scenario);

  // Before a tick's sensors fire: the lights and the objects the faults change.
  void BeforeSensing(sim::World& world, const Tick& t);
  // The frame the camera hands on at a camera tick, or nullopt (dropped);
  // `render` is called only when a new frame is needed.
  std::optional<sim::StereoFrame> Camera(const Tick& t,
                                         const std::function<sim::StereoFrame()>& render);
  // The scan the laser hands on at a laser tick, or nullopt (dropped).
  std::optional<sim::LaserScan> Laser(const Tick& t, sim::LaserScan scan);

  // The counts so far; `loop`'s motion faults copied in.
  FaultCounts counts(const SensorLoop& loop) const;
  const std::vector<ObjectMove>& moves() const { return moves_; }

 private:
  const Scenario& sc_;
  cv::RNG noise_rng_, spurious_rng_;
  std::optional<sim::StereoFrame> last_frame_;  // the last frame handed on (frozen_frames)
  double light_scale_ = 1.0;
  FaultCounts counts_;
  std::vector<ObjectMove> moves_;
};

}  // namespace salsa::harness
