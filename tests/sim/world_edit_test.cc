// World changes made by faults: lights scaled, feature bodies moved.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <stdexcept>
#include <utility>

#include "sim/random.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace salsa::sim {
namespace {

using testing::kBoxRoom;
using testing::WriteScene;

class WorldEditTest : public testing::StrictMujocoTest {};

WorldOptions Small() {
  WorldOptions o;
  o.camera.width_px = 160;
  o.camera.height_px = 120;
  return o;
}

TEST_F(WorldEditTest, ScalingTheLightsDarkensTheImageAndOneRestoresIt) {
  World world = World::Load(WriteScene("lights", kBoxRoom), Small());
  world.SetRobotPose({0.0, 0.0, 0.0});  // facing the east poster
  const double lit = cv::mean(world.RenderStereo().left_bgr)[1];
  world.SetLightScale(0.3);
  const double dim = cv::mean(world.RenderStereo().left_bgr)[1];
  world.SetLightScale(1.0);
  const double again = cv::mean(world.RenderStereo().left_bgr)[1];
  EXPECT_LT(dim, 0.6 * lit);
  EXPECT_DOUBLE_EQ(again, lit);
  EXPECT_THROW(world.SetLightScale(-0.1), std::invalid_argument);
  EXPECT_THROW(world.SetLightScale(2.5), std::invalid_argument);
}

// The columns of the pixels showing feature 0: how many, and their mean.
std::pair<int, double> FeatureColumns(const StereoFrame& f) {
  int n = 0;
  double sum = 0;
  for (int v = 0; v < f.object_ids.rows; ++v)
    for (int u = 0; u < f.object_ids.cols; ++u)
      if (f.object_ids.at<int>(v, u) == 0) ++n, sum += u;
  return {n, n > 0 ? sum / n : -1.0};
}

TEST_F(WorldEditTest, AMovedFeatureRendersAndReportsItsNewPlace) {
  World world = World::Load(WriteScene("move", kBoxRoom), Small());
  world.SetRobotPose({0.0, 0.0, 0.0});  // facing the east poster at y = 0
  const auto [n_before, col_before] = FeatureColumns(world.RenderStereo());
  ASSERT_GT(n_before, 100);
  EXPECT_NEAR(col_before, 80, 5);  // straight ahead

  world.MoveFeature("feature_east", 0.0, 1.2);  // along its wall, to the robot's left
  EXPECT_NEAR(world.features()[0].position_world.x(), 1.99, 1e-12);
  EXPECT_NEAR(world.features()[0].position_world.y(), 1.2, 1e-12);
  EXPECT_NEAR(world.features()[1].position_world.x(), 0.5, 1e-12);  // the other stays
  const auto [n_after, col_after] = FeatureColumns(world.RenderStereo());
  EXPECT_GT(n_after, 100);
  EXPECT_LT(col_after, 40);  // +y is the image's left when facing +x
  EXPECT_THROW(world.MoveFeature("feature_nowhere", 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace salsa::sim
