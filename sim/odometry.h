// Corrupts exact odometry increments with the model in odometry_options.h.
// Each noise term has its own seeded stream.
#pragma once

#include <cstdint>

#include "sim/odometry_options.h"
#include "sim/pose.h"
#include "sim/random.h"

namespace salsa::sim {

// Seeds of the three odometry noise streams, recorded in reports.
struct OdometrySeeds {
  std::uint64_t rot1 = 1;   // stream for drot1
  std::uint64_t trans = 2;  // stream for dtrans
  std::uint64_t rot2 = 3;   // stream for drot2

  // DeriveSeed(scenario_seed, "odometry.rot1" / "odometry.trans" / "odometry.rot2").
  static OdometrySeeds FromScenarioSeed(std::uint64_t scenario_seed);
};

class OdometryNoise {
 public:
  // options must be valid (asserted).
  OdometryNoise(const OdometryOptions& options, const OdometrySeeds& seeds);

  // The reading the robot's wheel encoders would report for the exact
  // increment `truth`. Draws one sample from each stream per call (also when
  // the variance is zero), so the streams stay in step whatever the motion.
  OdometryReading Corrupt(const OdometryReading& truth);

  const OdometrySeeds& seeds() const { return seeds_; }
  const OdometryOptions& options() const { return options_; }

 private:
  OdometryOptions options_;
  OdometrySeeds seeds_;
  GaussianStream rot1_, trans_, rot2_;
};

}  // namespace salsa::sim
