// Wheel-odometry error model: Thrun's sample_motion_model_odometry
// (Probabilistic Robotics, table 5.6) plus two systematic errors. The YAML
// `odometry:` section mirrors these fields.
//
// Per increment (drot1, dtrans, drot2), the systematic errors act first:
//   dtrans' = dtrans * (1 + scale_error)
//   drot2'  = drot2 + heading_drift_rad_per_m * dtrans
// then zero-mean Gaussian noise with these variances is added:
//   drot1: alpha1 * drot1^2 + alpha2 * dtrans^2
//   dtrans: alpha3 * dtrans^2 + alpha4 * (drot1^2 + drot2^2)
//   drot2: alpha1 * drot2^2 + alpha2 * dtrans^2
// (the variances use the true, not the systematically corrupted, increments).
// The random part shrinks as the tick rate grows (variance ~ increment^2), so the
// drift is dominated by the systematic errors at the default 50 Hz tick.
// Measured with the defaults (drive defaults, mean over 40 seeds, final position
// error / distance, tests/sim/odometry_test.cc): 4.0 % on an open 10 m path with
// two turns, 2.5 % on a 14 m rectangular loop, 3.7 % on a 40 m double loop.
#pragma once

#include <optional>
#include <string>

namespace salsa::sim {

struct OdometryOptions {
  double alpha1 = 0.02;       // rotation variance from rotation, rad^2/rad^2, >= 0
  double alpha2 = 0.0005;     // rotation variance from translation, rad^2/m^2, >= 0
  double alpha3 = 0.01;       // translation variance from translation, m^2/m^2, >= 0
  double alpha4 = 0.0001;     // translation variance from rotation, m^2/rad^2, >= 0
  double scale_error = 0.02;  // systematic distance error, fraction (0.02 = +2 %), (-0.5, 0.5)
  double heading_drift_rad_per_m =
      0.01;  // systematic heading error per metre driven, rad/m, |.| < 1

  // True when every noise term is zero (the readings are the exact increments).
  bool IsNoiseFree() const;

  // nullopt when valid, else a message naming the field and its value.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::sim
