// A world loaded without rendering (WorldOptions::render false, what a
// front-end cache hit loads): no EGL context, the laser and the truth work, and
// the exact scan with AddRangeNoise is CastLaser's scan to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/random.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace salsa::sim {
namespace {

using testing::kBoxRoom;
using testing::WriteScene;

class WorldHeadlessTest : public testing::StrictMujocoTest {};

WorldOptions Small(bool render) {
  WorldOptions o;
  o.camera.width_px = 160;
  o.camera.height_px = 120;
  o.render = render;
  return o;
}

TEST_F(WorldHeadlessTest, LoadsWithoutAContextAndRefusesToRender) {
  World world = World::Load(WriteScene("headless", kBoxRoom), Small(false));
  EXPECT_EQ(world.renderer().egl_platform, "none");
  EXPECT_THROW(world.RenderStereo(), std::logic_error);
  world.SetRobotPose({0.0, 0.0, 0.0});
  const LaserScan scan = world.CastLaserNoiseFree();
  int hits = 0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) hits += scan.Hit(i) ? 1 : 0;
  EXPECT_GT(hits, 0);
  EXPECT_FALSE(world.features().empty());
}

TEST_F(WorldHeadlessTest, TheExactScanWithRangeNoiseIsCastLasersScan) {
  World headless = World::Load(WriteScene("headless2", kBoxRoom), Small(false));
  World rendering = World::Load(WriteScene("headless3", kBoxRoom), Small(true));
  for (const Pose2D pose : {Pose2D{0.0, 0.0, 0.0}, Pose2D{0.5, -0.4, 2.0}}) {
    headless.SetRobotPose(pose);
    rendering.SetRobotPose(pose);
    GaussianStream a(42), b(42);
    const LaserScan cast = rendering.CastLaser(a);
    LaserScan rebuilt = headless.CastLaserNoiseFree();
    AddRangeNoise(&rebuilt, rendering.options().laser.range_noise_m, b);
    ASSERT_EQ(cast.ranges_m.size(), rebuilt.ranges_m.size());
    for (std::size_t i = 0; i < cast.ranges_m.size(); ++i) {
      if (std::isnan(cast.ranges_m[i])) {
        EXPECT_TRUE(std::isnan(rebuilt.ranges_m[i])) << i;
      } else {
        EXPECT_EQ(cast.ranges_m[i], rebuilt.ranges_m[i]) << i;  // bit for bit
      }
    }
    EXPECT_EQ(a.Normal(0.0, 1.0), b.Normal(0.0, 1.0));  // the same number of draws
  }
}

}  // namespace
}  // namespace salsa::sim
