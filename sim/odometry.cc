#include "sim/odometry.h"

#include <cassert>
#include <cmath>

namespace salsa::sim {

OdometrySeeds OdometrySeeds::FromScenarioSeed(std::uint64_t scenario_seed) {
  return {DeriveSeed(scenario_seed, "odometry.rot1"), DeriveSeed(scenario_seed, "odometry.trans"),
          DeriveSeed(scenario_seed, "odometry.rot2")};
}

OdometryNoise::OdometryNoise(const OdometryOptions& options, const OdometrySeeds& seeds)
    : options_(options), seeds_(seeds), rot1_(seeds.rot1), trans_(seeds.trans), rot2_(seeds.rot2) {
  assert(!options_.Validate());
}

OdometryReading OdometryNoise::Corrupt(const OdometryReading& truth) {
  const OdometryOptions& o = options_;
  const double r1 = truth.drot1_rad, t = truth.dtrans_m, r2 = truth.drot2_rad;
  const double var_rot1 = o.alpha1 * r1 * r1 + o.alpha2 * t * t;
  const double var_trans = o.alpha3 * t * t + o.alpha4 * (r1 * r1 + r2 * r2);
  const double var_rot2 = o.alpha1 * r2 * r2 + o.alpha2 * t * t;
  // One sample per stream per call, whatever the variances.
  const double n_rot1 = rot1_.Standard();
  const double n_trans = trans_.Standard();
  const double n_rot2 = rot2_.Standard();
  OdometryReading out;
  out.drot1_rad = r1 + std::sqrt(var_rot1) * n_rot1;
  out.dtrans_m = t * (1.0 + o.scale_error) + std::sqrt(var_trans) * n_trans;
  out.drot2_rad = r2 + o.heading_drift_rad_per_m * t + std::sqrt(var_rot2) * n_rot2;
  return out;
}

}  // namespace salsa::sim
