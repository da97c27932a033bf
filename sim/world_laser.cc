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
    const double sample = noise ? noise->Normal(0.0, o.range_noise_m) : 0.0;
    if (r < 0.0 || r > o.max_range_m || geom < 0) {
      scan.truth_ranges_m[i] = scan.ranges_m[i] = kNaN;
      scan.hit_geom_ids[i] = -1;
      continue;
    }
    scan.truth_ranges_m[i] = r;
    scan.ranges_m[i] = std::max(0.0, r + sample);
    scan.hit_geom_ids[i] = geom;
  }
  return scan;
}

}  // namespace

LaserScan World::CastLaser(GaussianStream& noise) const {
  return Cast(*impl_, &noise);
}
LaserScan World::CastLaserNoiseFree() const {
  return Cast(*impl_, nullptr);
}

}  // namespace salsa::sim
