// The planar laser: exact ranges, no self-hits, "no return", seeded noise.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace salsa::sim {
namespace {

using testing::kBoxRoom;
using testing::WriteScene;

class LaserTest : public testing::StrictMujocoTest {};

// Distance along (x, y) + t (cos a, sin a) to the first of: the room's inner
// faces (x, y = +-2) and the pillar (circle r = 0.2 at (-1, -1)).
double AnalyticRange(double x, double y, double a) {
  const double c = std::cos(a), s = std::sin(a);
  double t = 1e300;
  if (c > 1e-12) t = std::min(t, (2 - x) / c);
  if (c < -1e-12) t = std::min(t, (-2 - x) / c);
  if (s > 1e-12) t = std::min(t, (2 - y) / s);
  if (s < -1e-12) t = std::min(t, (-2 - y) / s);
  const double ox = x + 1, oy = y + 1;  // relative to the pillar
  const double b = ox * c + oy * s, q = ox * ox + oy * oy - 0.04;
  const double disc = b * b - q;
  if (disc >= 0) {
    const double t0 = -b - std::sqrt(disc);
    if (t0 > 0) t = std::min(t, t0);
  }
  return t;
}

TEST_F(LaserTest, NoiseFreeRangesMatchAnalyticDistances) {
  World world = World::Load(WriteScene("laser", kBoxRoom), WorldOptions{});
  for (const Pose2D pose :
       {Pose2D{0.3, -0.5, 0.7}, Pose2D{-0.4, -0.6, -2.0}, Pose2D{1.5, 1.2, 3.0}}) {
    world.SetRobotPose(pose);
    const LaserScan scan = world.CastLaserNoiseFree();
    ASSERT_EQ(scan.ranges_m.size(), 361u);
    EXPECT_DOUBLE_EQ(scan.angle_min_rad, -M_PI);
    EXPECT_DOUBLE_EQ(scan.angle_increment_rad, 2 * M_PI / 361);
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double expected = AnalyticRange(pose.x_m, pose.y_m, pose.theta_rad + scan.AngleRad(i));
      ASSERT_TRUE(scan.Hit(i)) << i;
      EXPECT_NEAR(scan.truth_ranges_m[i], expected, 1e-6) << "beam " << i;
      EXPECT_EQ(scan.ranges_m[i], scan.truth_ranges_m[i]);
    }
  }
}

TEST_F(LaserTest, RobotNeverHitsItself) {
  WorldOptions o;
  o.laser.height_m = 0.05;  // inside the robot's own base cylinder
  World world = World::Load(WriteScene("self", kBoxRoom), o);
  world.SetRobotPose({0.1, 0.2, 0.3});
  const LaserScan scan = world.CastLaserNoiseFree();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    ASSERT_TRUE(scan.Hit(i));
    EXPECT_NE(world.GeomClass(scan.hit_geom_ids[i]), kNone) << "beam " << i << " hit the robot";
    EXPECT_GT(scan.truth_ranges_m[i], 1.0);
  }
}

TEST_F(LaserTest, NothingWithinMaxRangeIsNoReturnNotANumber) {
  WorldOptions o;
  o.laser.max_range_m = 1.5;
  World world = World::Load(WriteScene("noreturn", kBoxRoom), o);
  world.SetRobotPose({0, 0, 0});
  const LaserScan scan = world.CastLaserNoiseFree();
  int hits = 0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double expected = AnalyticRange(0, 0, scan.AngleRad(i));
    if (expected > 1.5) {
      EXPECT_FALSE(scan.Hit(i));
      EXPECT_TRUE(std::isnan(scan.ranges_m[i]));
      EXPECT_TRUE(std::isnan(scan.truth_ranges_m[i]));
    } else {
      ++hits;
      EXPECT_NEAR(scan.truth_ranges_m[i], expected, 1e-6);
    }
  }
  EXPECT_GT(hits, 0);  // the pillar, 1.21 m away
}

TEST_F(LaserTest, RangeNoiseIsSeededGaussianWithTheConfiguredSigma) {
  WorldOptions o;
  o.laser.range_noise_m = 0.02;
  World world = World::Load(WriteScene("noise", kBoxRoom), o);
  world.SetRobotPose({0.2, 0.1, 0.4});
  GaussianStream a(DeriveSeed(7, "laser.range")), b(DeriveSeed(7, "laser.range"));
  const LaserScan first = world.CastLaser(a);
  EXPECT_EQ(first.ranges_m, world.CastLaser(b).ranges_m);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int scan_index = 0; scan_index < 30; ++scan_index) {
    const LaserScan s = scan_index == 0 ? first : world.CastLaser(a);
    for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
      const double e = s.ranges_m[i] - s.truth_ranges_m[i];
      sum += e, sum2 += e * e, ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.02, 0.02 * 0.05);
}

TEST_F(LaserTest, PartialFieldOfViewSamplesBothEdges) {
  WorldOptions o;
  o.laser.fov_deg = 180;
  o.laser.beams = 181;
  World world = World::Load(WriteScene("fov", kBoxRoom), o);
  world.SetRobotPose({0, 0, 0});
  const LaserScan scan = world.CastLaserNoiseFree();
  EXPECT_DOUBLE_EQ(scan.AngleRad(0), -M_PI / 2);
  EXPECT_NEAR(scan.AngleRad(180), M_PI / 2, 1e-12);
  EXPECT_NEAR(scan.truth_ranges_m[90], 2.0, 1e-9);   // straight ahead: the east wall
  EXPECT_NEAR(scan.truth_ranges_m[180], 2.0, 1e-9);  // left: the north wall
}

}  // namespace
}  // namespace salsa::sim
