// World: the planar laser.
#include <cmath>
#include <limits>

#include "sim/world.h"
#include "sim/world_impl.h"

namespace salsa::sim {
namespace {

LaserScan Cast(const World::Impl& w, GaussianStream* noise) {
  const LaserOptions& o = w.options.laser;
  LaserScan scan;
  scan.angle_min_rad = o.AngleMinRad();
  scan.angle_increment_rad = o.AngleIncrementRad();
  scan.max_range_m = o.max_range_m;
  scan.height_m = o.height_m;
  scan.robot_pose = w.pose;
  scan.ranges_m.resize(o.beams);
  scan.truth_ranges_m.resize(o.beams);
  scan.hit_geom_ids.resize(o.beams);
  const double* origin = w.d->site_xpos + 3 * w.laser_site;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < o.beams; ++i) {
    const double a = w.pose.theta_rad + scan.angle_min_rad + scan.angle_increment_rad * i;
    const mjtNum dir[3] = {std::cos(a), std::sin(a), 0.0};
    int geom = -1;
    // All geom groups, static geoms included, the robot's body excluded.
    const double r = mj_ray(w.m, w.d, origin, dir, nullptr, 1, w.robot_body, &geom);
    if (r < 0.0 || r > o.max_range_m || geom < 0) {
      scan.truth_ranges_m[i] = scan.ranges_m[i] = kNaN;
      scan.hit_geom_ids[i] = -1;
      continue;
    }
    scan.truth_ranges_m[i] = scan.ranges_m[i] = r;
    scan.hit_geom_ids[i] = geom;
  }
  if (noise) AddRangeNoise(&scan, o.range_noise_m, *noise);
  return scan;
}

}  // namespace

void AddRangeNoise(LaserScan* scan, double sigma_m, GaussianStream& noise) {
  for (std::size_t i = 0; i < scan->truth_ranges_m.size(); ++i) {
    const double sample = noise.Normal(0.0, sigma_m);
    const double r = scan->truth_ranges_m[i];
    scan->ranges_m[i] = std::isnan(r) ? r : std::max(0.0, r + sample);
  }
}

LaserScan World::CastLaser(GaussianStream& noise) const {
  return Cast(*impl_, &noise);
}
LaserScan World::CastLaserNoiseFree() const {
  return Cast(*impl_, nullptr);
}

}  // namespace salsa::sim
