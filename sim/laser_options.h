// The robot's planar laser range finder. The YAML `laser:` section mirrors
// these fields.
#pragma once

#include <optional>
#include <string>

namespace salsa::sim {

struct LaserOptions {
  int beams = 361;              // number of beams per scan, [1, 100000]
  double fov_deg = 360.0;       // angular field of view centred on robot +x, degrees, (0, 360]
  double max_range_m = 8.0;     // hits farther than this are "no return", metres, > 0
  double range_noise_m = 0.01;  // standard deviation of additive Gaussian range noise, metres, >= 0
  double height_m = 0.3;        // scan plane above the floor, metres, > 0
  double rate_hz = 10.0;        // scans per second, > 0; tick_hz / rate_hz must be an integer

  // Beam i points at angle_min + i * increment (robot frame). A full circle
  // (fov 360) has increment fov/beams and angle_min -pi (no beam twice);
  // otherwise increment fov/(beams-1), angle_min -fov/2, both edges sampled
  // (one beam: angle 0).
  double AngleMinRad() const;
  double AngleIncrementRad() const;

  // nullopt when valid, else a message naming the field and its value.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::sim
