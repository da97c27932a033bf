// Path following: exact arrival, constant speed, loops close.
#include "sim/drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angles.h"

namespace salsa::sim {
namespace {

double PathLength(const Pose2D& start, const std::vector<Waypoint>& w) {
  double len = 0, x = start.x_m, y = start.y_m;
  for (const Waypoint& p : w) len += std::hypot(p.x_m - x, p.y_m - y), x = p.x_m, y = p.y_m;
  return len;
}

TEST(PathDriver, EndsOnTheLastWaypoint) {
  const Pose2D start{0.3, -0.2, 1.0};
  const std::vector<Waypoint> path{{2.0, 0.0}, {2.5, 1.7}, {-0.4, 1.1}};
  PathDriver driver(start, path, DriveOptions{});
  while (!driver.Done()) driver.Step();
  EXPECT_LT(std::hypot(driver.pose().x_m + 0.4, driver.pose().y_m - 1.1), 0.01);
  EXPECT_EQ(driver.pose().x_m, -0.4);  // snapped exactly
  EXPECT_EQ(driver.pose().y_m, 1.1);
  EXPECT_NEAR(driver.distance_travelled_m(), PathLength(start, path), 1e-9);
}

TEST(PathDriver, LoopReturnsToTheStart) {
  const Pose2D start{1.0, 1.0, 0.0};
  const std::vector<Waypoint> loop{{4, 1}, {4, 3}, {1, 3}, {1, 1}};
  const std::vector<Pose2D> poses = DriveTrajectory(start, loop, DriveOptions{});
  EXPECT_EQ(poses.front().x_m, 1.0);
  EXPECT_EQ(poses.back().x_m, 1.0);
  EXPECT_EQ(poses.back().y_m, 1.0);
}

TEST(PathDriver, MovesAtConstantSpeedAndTurnRatePerTick) {
  DriveOptions o;
  o.speed_mps = 0.5;
  o.turn_rate_dps = 90;
  o.tick_hz = 20;
  const Pose2D start{0, 0, 0};
  const std::vector<Waypoint> path{{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  const std::vector<Pose2D> poses = DriveTrajectory(start, path, o);
  const double dt = 1.0 / o.tick_hz;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const double moved =
        std::hypot(poses[k].x_m - poses[k - 1].x_m, poses[k].y_m - poses[k - 1].y_m);
    const double turned =
        std::abs(geometry::WrapAngle(poses[k].theta_rad - poses[k - 1].theta_rad));
    EXPECT_LE(moved, o.speed_mps * dt + 1e-12);
    EXPECT_LE(turned, M_PI / 2 * dt + 1e-12);
    // Time is shared, never lost: each full tick moves or turns (or both) for 1/tick_hz.
    if (k + 1 < poses.size()) {
      EXPECT_NEAR(moved / o.speed_mps + turned / (M_PI / 2), dt, 1e-9) << k;
    }
  }
  // 4 m at 0.5 m/s plus three quarter turns at 90 deg/s: 8 s + 3 s = 11 s = 220 ticks.
  EXPECT_EQ(poses.size(), 221u);
}

TEST(PathDriver, SkipsWaypointsAtTheCurrentPosition) {
  PathDriver driver({1, 1, 0.5}, {{1, 1}, {1, 1}}, DriveOptions{});
  EXPECT_FALSE(driver.Done());
  const Pose2D p = driver.Step();
  EXPECT_TRUE(driver.Done());
  EXPECT_EQ(p.theta_rad, 0.5);  // no turn towards a point it is already on
  EXPECT_EQ(driver.tick(), 1);
}

TEST(PathDriver, TurnsTheShortWay) {
  PathDriver driver({0, 0, 0.1}, {{0, -1}}, DriveOptions{});
  driver.Step();
  EXPECT_LT(driver.pose().theta_rad, 0.1);
  while (!driver.Done()) driver.Step();
  EXPECT_NEAR(driver.turned_rad(), M_PI / 2 + 0.1, 1e-12);
}

TEST(PathDriver, AHalfTurnGoesClockwise) {
  // Facing +x, the next waypoint straight behind: exactly pi to turn either way.
  PathDriver driver({1, 0, 0}, {{0, 0}}, DriveOptions{});
  driver.Step();
  EXPECT_LT(driver.pose().theta_rad, 0.0);
  while (!driver.Done()) driver.Step();
  EXPECT_NEAR(driver.turned_rad(), M_PI, 1e-12);
}

}  // namespace
}  // namespace salsa::sim
