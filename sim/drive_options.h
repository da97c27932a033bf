// How the simulated robot drives its path. The YAML `drive:` section (if any)
// mirrors these fields.
//
// Tick rule: the simulation advances in ticks of 1/tick_hz seconds; every tick
// yields the exact pose and one odometry increment. A sensor with rate r fires on
// tick k when k % (tick_hz / r) == 0, tick 0 included, so tick_hz / r must be a
// whole number (within 1e-9 relative): e.g. 50 Hz ticks, 5 Hz camera every 10th
// tick, 10 Hz laser every 5th. ValidateSensorRates() checks this.
#pragma once

#include <optional>
#include <string>

namespace salsa::sim {

struct DriveOptions {
  double speed_mps = 0.4;       // forward speed while driving, m/s, > 0
  double turn_rate_dps = 45.0;  // turn-in-place rate, degrees/s, > 0
  double tick_hz = 50.0;        // simulation and odometry rate, Hz, (0, 10000]

  // nullopt when valid, else a message naming the field and its value.
  std::optional<std::string> Validate() const;
};

// Ticks between two samples of a sensor at rate_hz, or nullopt when tick_hz /
// rate_hz is not a positive whole number.
std::optional<long> TicksPerSample(double tick_hz, double rate_hz);

// nullopt when camera_rate_hz and laser_rate_hz both divide tick_hz, else a
// message naming the offending rate, e.g. "camera.rate_hz = 7 does not divide
// drive.tick_hz = 50 into whole ticks".
std::optional<std::string> ValidateSensorRates(const DriveOptions& drive, double camera_rate_hz,
                                               double laser_rate_hz);

}  // namespace salsa::sim
