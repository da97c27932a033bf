// World loading: the robot is added, features found, bad input reported.
#include "sim/world.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/errors.h"
#include "tests/sim/sim_test_support.h"

namespace salsa::sim {
namespace {

using testing::kBoxRoom;
using testing::WriteScene;

class WorldTest : public testing::StrictMujocoTest {};

TEST_F(WorldTest, LoadsSceneFindsFeaturesAndReportsRenderer) {
  World world = World::Load(WriteScene("load", kBoxRoom), WorldOptions{});
  ASSERT_EQ(world.features().size(), 2u);
  EXPECT_EQ(world.features()[0].name, "east");
  EXPECT_EQ(world.features()[0].body_name, "feature_east");
  EXPECT_NEAR(world.features()[0].position_world.x(), 1.99, 1e-12);
  EXPECT_NEAR(world.features()[0].position_world.z(), 1.2, 1e-12);
  EXPECT_EQ(world.features()[1].name, "north");
  EXPECT_TRUE(world.warnings().empty()) << world.warnings().front();
  const RendererInfo& r = world.renderer();
  EXPECT_FALSE(r.egl_platform.empty());
  EXPECT_FALSE(r.egl_vendor.empty());
  EXPECT_FALSE(r.gl_renderer.empty());
  EXPECT_FALSE(r.gl_version.empty());
}

TEST_F(WorldTest, BodyRotationIsTheSceneOrientation) {
  World world = World::Load(WriteScene("rotation", kBoxRoom), WorldOptions{});
  // feature_east: xyaxes="0 -1 0 0 0 1", so x = -y_world, y = z_world, z = x × y = -x_world
  // (it faces into the room, -x); feature_north has no orientation: identity.
  const Eigen::Matrix3d east = world.BodyRotationWorld(world.features()[0].body_id);
  EXPECT_TRUE(east.col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12)) << east;
  EXPECT_TRUE(east.col(1).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12)) << east;
  EXPECT_TRUE(east.col(2).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12)) << east;
  EXPECT_TRUE(world.BodyRotationWorld(world.features()[1].body_id).isIdentity(1e-12));
  EXPECT_TRUE(world.BodyRotationWorld(0).isIdentity(1e-12));  // the world body
  EXPECT_THROW(world.BodyRotationWorld(-1), std::out_of_range);
  EXPECT_THROW(world.BodyRotationWorld(100000), std::out_of_range);
}

TEST_F(WorldTest, ClassifiesGeomsByNameConvention) {
  World world = World::Load(WriteScene("classes", kBoxRoom), WorldOptions{});
  // Geom order: worldbody geoms (floor, four walls, pillar, ceiling), the two
  // posters, then the robot.
  EXPECT_EQ(world.GeomClass(0), kFloor);
  EXPECT_EQ(world.GeomClass(1), kWall);
  EXPECT_EQ(world.GeomClass(5), kOther);
  EXPECT_EQ(world.GeomClass(6), kOther);
  EXPECT_EQ(world.GeomClass(7), 0);
  EXPECT_EQ(world.GeomClass(8), 1);
  EXPECT_EQ(world.GeomName(9), "robot_base");
  EXPECT_EQ(world.GeomClass(9), kNone);
}

TEST_F(WorldTest, MissingFileIsAnInputErrorNamingIt) {
  try {
    World::Load("/nonexistent/dir/scene.xml", WorldOptions{});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/scene.xml"), std::string::npos)
        << e.what();
  }
}

TEST_F(WorldTest, CompileErrorPassesMujocoMessageOn) {
  const auto path = WriteScene(
      "broken", R"(<mujoco><worldbody><geom type="box" size="1 1"/></worldbody></mujoco>)");
  try {
    World::Load(path, WorldOptions{});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find("size"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line for the CLI: " << what;
  }
}

TEST_F(WorldTest, MissingTextureIsAnInputErrorOnOneLine) {
  const auto path = WriteScene(
      "notexture", R"(<mujoco><asset><texture name="t" type="2d" file="nope.png"/></asset>
      <worldbody><geom type="box" size="1 1 1"/></worldbody></mujoco>)");
  try {
    World::Load(path, WorldOptions{});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("PNG"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST_F(WorldTest, InvalidOptionsAreAnInputErrorNamingTheField) {
  WorldOptions o;
  o.camera.width_px = 0;
  try {
    World::Load(WriteScene("badopt", kBoxRoom), o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "camera.width_px must be in [1, 4096] (got 0)");
  }
}

TEST_F(WorldTest, SceneWithoutFeaturesWarns) {
  World world = World::Load(
      WriteScene("nofeature",
                 R"(<mujoco><worldbody><geom name="wall" type="box" size="1 1 1" pos="3 0 1"/>
                                 </worldbody></mujoco>)"),
      WorldOptions{});
  ASSERT_EQ(world.warnings().size(), 1u);
  EXPECT_NE(world.warnings()[0].find("scene has no feature_ body"), std::string::npos);
}

TEST_F(WorldTest, ReservedRobotNameInSceneIsAnInputError) {
  const auto path =
      WriteScene("reserved", R"(<mujoco><worldbody><body name="robot_dock" pos="1 0 0">
      <geom type="box" size="0.1 0.1 0.1"/></body></worldbody></mujoco>)");
  EXPECT_THROW(World::Load(path, WorldOptions{}), InputError);
}

TEST_F(WorldTest, IsMovableAndKeepsWorking) {
  World a = World::Load(WriteScene("move", kBoxRoom), WorldOptions{});
  World b = std::move(a);
  b.SetRobotPose({0.5, 0.25, 0.3});
  EXPECT_DOUBLE_EQ(b.robot_pose().x_m, 0.5);
  const LaserScan scan = b.CastLaserNoiseFree();
  EXPECT_EQ(scan.ranges_m.size(), 361u);
  World c = World::Load(WriteScene("move", kBoxRoom), WorldOptions{});
  c = std::move(b);
  EXPECT_EQ(c.RenderStereo().left_bgr.cols, 640);
}

TEST_F(WorldTest, TwoWorldsRenderIndependently) {
  WorldOptions small;
  small.camera.width_px = 64;
  small.camera.height_px = 48;
  World a = World::Load(WriteScene("two", kBoxRoom), small);
  World b = World::Load(WriteScene("two", kBoxRoom), WorldOptions{});
  EXPECT_EQ(a.RenderStereo().left_bgr.cols, 64);
  EXPECT_EQ(b.RenderStereo().left_bgr.cols, 640);
  EXPECT_EQ(a.RenderStereo().left_bgr.rows, 48);
}

}  // namespace
}  // namespace salsa::sim
