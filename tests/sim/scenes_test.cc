// Every shipped scene (scenes/*/scene.xml) loads with the robot attached and
// its cameras and laser work.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>

#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace salsa::sim {
namespace {

std::vector<std::filesystem::path> ShippedScenes() {
  std::vector<std::filesystem::path> scenes;
  const std::filesystem::path root = std::filesystem::path(SALSA_SOURCE_DIR) / "scenes";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(root, ec)) {
    const auto scene = entry.path() / "scene.xml";
    if (entry.is_directory() && std::filesystem::is_regular_file(scene)) scenes.push_back(scene);
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

// A free pose: the first cell centre, scanning from the middle of the grid
// outwards, with 0.5 m of clearance.
std::optional<Pose2D> FreePose(const World& world) {
  const TruthGrid g = world.RasterizeTruthGrid(0.25);
  const double cx = 0.5 * (g.min_x_m + g.max_x_m), cy = 0.5 * (g.min_y_m + g.max_y_m);
  for (double r = 0; r < 0.5 * std::max(g.max_x_m - g.min_x_m, g.max_y_m - g.min_y_m); r += 0.25) {
    for (int k = 0; k < 16; ++k) {
      const Pose2D p{cx + r * std::cos(k * M_PI / 8), cy + r * std::sin(k * M_PI / 8), 0.0};
      if (!world.FindBlocker(p, p, 0.5)) return p;
    }
  }
  return std::nullopt;
}

class ShippedScenesTest : public testing::StrictMujocoTest {};

TEST_F(ShippedScenesTest, EverySceneLoadsAndItsSensorsWork) {
  const auto scenes = ShippedScenes();
  if (scenes.empty()) GTEST_SKIP() << "no scenes/*/scene.xml yet";
  for (const auto& path : scenes) {
    SCOPED_TRACE(path.string());
    World world = World::Load(path, WorldOptions{});
    for (const auto& w : world.warnings()) ADD_FAILURE() << w;
    EXPECT_FALSE(world.features().empty());
    const auto pose = FreePose(world);
    ASSERT_TRUE(pose) << "no free pose with 0.5 m clearance";
    int features_seen = 0;
    double most_texture = 0;  // a bare wall close up is flat; some heading must not be
    for (int k = 0; k < 4; ++k) {
      world.SetRobotPose({pose->x_m, pose->y_m, k * M_PI / 2});
      const StereoFrame f = world.RenderStereo();
      ASSERT_EQ(f.left_bgr.size(), cv::Size(640, 480));
      cv::Scalar mean, sd;
      cv::meanStdDev(f.left_bgr, mean, sd);
      EXPECT_GT(mean[0] + mean[1] + mean[2], 30.0) << "a dark image at heading " << k * 90;
      most_texture = std::max(most_texture, sd[0] + sd[1] + sd[2]);
      cv::meanStdDev(f.right_bgr, mean, sd);
      EXPECT_GT(mean[0] + mean[1] + mean[2], 30.0);
      EXPECT_GT(cv::countNonZero(f.object_ids != kNone), 0);
      features_seen += static_cast<int>(f.visible.size());
      const LaserScan scan = world.CastLaserNoiseFree();
      int hits = 0;
      for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
        if (!scan.Hit(i)) continue;
        ++hits;
        EXPECT_GT(scan.truth_ranges_m[i], 0.5);  // clearance 0.5: nothing nearer, robot excluded
        EXPECT_NE(world.GeomClass(scan.hit_geom_ids[i]), kNone);
      }
      EXPECT_GT(hits, 0);
    }
    EXPECT_GT(most_texture, 5.0) << "flat images at " << pose->x_m << "," << pose->y_m;
    EXPECT_GT(features_seen, 0) << "no feature seen from " << pose->x_m << "," << pose->y_m;
    const TruthGrid grid = world.RasterizeTruthGrid(0.1);
    EXPECT_GT(std::count(grid.occupied.begin(), grid.occupied.end(), 1), 0);
  }
}

}  // namespace
}  // namespace salsa::sim
