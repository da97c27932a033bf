// Truth grid and blocked paths: scene geometry at laser height.
#include <gtest/gtest.h>

#include "sim/errors.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace salsa::sim {
namespace {

using testing::kBoxRoom;
using testing::WriteScene;

class TruthGridTest : public testing::StrictMujocoTest {};

bool At(const TruthGrid& g, double x, double y) {
  return g.Occupied(g.CellX(x), g.CellY(y));
}

TEST_F(TruthGridTest, WallsAndPillarLandInTheirCells) {
  World world = World::Load(WriteScene("grid", kBoxRoom), WorldOptions{});
  const TruthGrid g = world.RasterizeTruthGrid(0.1);
  EXPECT_DOUBLE_EQ(g.cell_m, 0.1);
  EXPECT_NEAR(g.min_x_m, -2.1, 1e-12);
  EXPECT_NEAR(g.max_y_m, 2.1, 1e-12);
  EXPECT_EQ(g.occupied.size(), static_cast<std::size_t>(g.width * g.height));
  for (double t = -2.05; t <= 2.05; t += 0.1) {
    EXPECT_TRUE(At(g, 2.05, t)) << "east wall at y " << t;
    EXPECT_TRUE(At(g, -2.05, t)) << "west wall";
    EXPECT_TRUE(At(g, t, 2.05)) << "north wall";
    EXPECT_TRUE(At(g, t, -2.05)) << "south wall";
  }
  EXPECT_TRUE(At(g, -1.0, -1.0));  // pillar
  EXPECT_TRUE(At(g, -1.15, -1.0));
  EXPECT_FALSE(At(g, -1.25, -1.0));
  EXPECT_FALSE(At(g, 0.0, 0.0));
  EXPECT_FALSE(At(g, 1.95, 0.0));   // the poster is above laser height, the wall starts at 2.0
  EXPECT_FALSE(At(g, 1.95, 1.95));  // just inside the north-east corner
  EXPECT_FALSE(At(g, 2.25, 0.0));   // outside: the margin cell
  // Every occupied cell is within the walls' outer bounds.
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix)
      if (g.Occupied(ix, iy)) {
        EXPECT_GE(g.origin_x_m + (ix + 1) * g.cell_m, -2.1 - 1e-9);
        EXPECT_LE(g.origin_x_m + ix * g.cell_m, 2.1 + 1e-9);
      }
}

TEST_F(TruthGridTest, ThinAndRotatedObstaclesAreNotMissed) {
  World world = World::Load(WriteScene("thin", R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom name="wall_thin" type="box" pos="0.55 0 1" size="0.01 1 1"/>
    <geom name="crate" type="box" pos="-1 2 0.25" size="0.3 0.3 0.25" euler="0 0 45"/>
    <geom name="ball" type="sphere" pos="2 2 0.4" size="0.15"/>
    <geom name="shelf" type="box" pos="2 -2 1" size="0.2 0.2 0.5"/>
    <body name="feature_box" pos="0 -1 0.3"><geom type="box" size="0.05 0.05 0.05"/></body>
  </worldbody>
</mujoco>)"),
                            WorldOptions{});
  const TruthGrid g = world.RasterizeTruthGrid(0.1);
  EXPECT_TRUE(At(g, 0.55, 0.0));  // 2 cm wall inside one 10 cm column
  EXPECT_FALSE(At(g, 0.45, 0.0));
  EXPECT_FALSE(At(g, 0.65, 0.0));
  EXPECT_TRUE(At(g, -1.0, 2.0));
  EXPECT_TRUE(At(g, -1.0, 2.0 + 0.4));         // the rotated crate's corner reaches 0.42 along +y
  EXPECT_FALSE(At(g, -1.0 + 0.3, 2.0 + 0.3));  // but not the axis-aligned box's corner
  // Sphere of r = 0.15 centred 0.1 above the plane: a circle of r = 0.112.
  EXPECT_TRUE(At(g, 2.05, 2.05));
  EXPECT_FALSE(At(g, 2.25, 2.05));
  EXPECT_FALSE(At(g, 2.0, -2.0));  // the shelf starts at z = 0.5, above the laser
  EXPECT_TRUE(At(g, 0.0, -1.0));   // feature geoms are obstacles too
}

TEST_F(TruthGridTest, RejectsANonPositiveCellSize) {
  World world = World::Load(WriteScene("grid", kBoxRoom), WorldOptions{});
  EXPECT_THROW(world.RasterizeTruthGrid(0.0), InputError);
}

TEST_F(TruthGridTest, SegmentThroughAWallIsBlockedAndNamesIt) {
  World world = World::Load(WriteScene("block", kBoxRoom), WorldOptions{});
  std::string what;
  EXPECT_TRUE(world.SegmentBlocked({0, 0, 0}, {3, 0, 0}, 0.0, &what));
  // The poster hung on wall_e at camera height is the first thing the body meets.
  EXPECT_EQ(what, "unnamed geom 7 of body 'feature_east'");
  EXPECT_TRUE(world.SegmentBlocked({0, -0.6, 0}, {3, -0.6, 0}, 0.0, &what));
  EXPECT_EQ(what, "geom 'wall_e' of body 'world'");
  EXPECT_FALSE(world.SegmentBlocked({0, 0, 0}, {1, 0.5, 0}, 0.2, &what));
}

// The laser sees nothing of a shelf from 0.5 m up, but the robot's body (up to
// the camera) does not fit under it: clearance is checked at every height.
TEST_F(TruthGridTest, AnObstacleAboveTheLaserPlaneStillBlocksTheRobot) {
  const char* scene = R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom name="wall" type="box" pos="3 0 1" size="0.05 3 1"/>
    <geom name="shelf" type="box" pos="2 -2 1" size="0.2 0.2 0.5"/>
  </worldbody>
</mujoco>)";
  World world = World::Load(WriteScene("above", scene), WorldOptions{});
  const auto blocker = world.FindBlocker({2, -2, 0}, {2, -2, 0}, 0.0);
  ASSERT_TRUE(blocker);
  EXPECT_EQ(blocker->geom_name, "shelf");
  WorldOptions low;
  low.camera.height_m = 0.4;  // a robot lower than the shelf drives under it
  low.laser.height_m = 0.3;
  World under = World::Load(WriteScene("under", scene), low);
  EXPECT_FALSE(under.FindBlocker({2, -2, 0}, {2, -2, 0}, 0.0));
}

TEST_F(TruthGridTest, WaypointInsideAnObstacleIsBlocked) {
  World world = World::Load(WriteScene("inside", kBoxRoom), WorldOptions{});
  const auto blocker = world.FindBlocker({-1, -1, 0}, {-1, -1, 0}, 0.0);
  ASSERT_TRUE(blocker);
  EXPECT_EQ(blocker->geom_name, "pillar");
  EXPECT_EQ(blocker->clearance_m, 0.0);
}

TEST_F(TruthGridTest, ClearanceWidensTheSweptPath) {
  World world = World::Load(WriteScene("clearance", kBoxRoom), WorldOptions{});
  // Passes 0.1 m from the pillar's surface (x = -1.3 vs surface at -1.2).
  const Pose2D a{-1.3, -1.8, 0}, b{-1.3, -0.2, 0};
  EXPECT_FALSE(world.FindBlocker(a, b, 0.05));
  const auto blocker = world.FindBlocker(a, b, 0.15);
  ASSERT_TRUE(blocker);
  EXPECT_EQ(blocker->geom_name, "pillar");
  EXPECT_NEAR(blocker->clearance_m, 0.1, 1e-3);
}

}  // namespace
}  // namespace salsa::sim
