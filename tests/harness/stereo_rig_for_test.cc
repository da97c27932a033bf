// The stereo rig the measurer triangulates with is where the simulator put the
// cameras: change the mount in a scenario and the rig follows.
#include "harness/stereo_rig_for.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/scenario.h"
#include "harness/world_loader.h"

namespace salsa::harness {
namespace {

TEST(RigFor, TakesTheMountAndIntrinsicsOfTheSimulatorsCamera) {
  sim::StereoCameraOptions camera;
  camera.baseline_m = 0.3;
  camera.height_m = 0.8;
  const stereo::StereoRig rig = RigFor(camera.Intrinsics(), sim::StereoMountOf(camera));
  EXPECT_FALSE(rig.Validate().has_value());
  EXPECT_DOUBLE_EQ(rig.baseline_m, 0.3);
  EXPECT_EQ(rig.fx, camera.Intrinsics().fx);
  EXPECT_EQ(rig.cx, camera.Intrinsics().cx);
  EXPECT_TRUE(
      rig.T_robot_left_camera.translation().isApprox(Eigen::Vector3d(0.0, 0.15, 0.8), 1e-15));
  EXPECT_TRUE(rig.T_robot_left_camera.linear().isApprox(stereo::ForwardLookingRotation(), 1e-15));
}

// The rig against the poses MuJoCo renders the two cameras at, in a scenario
// whose camera is lower and wider than the default.
TEST(RigFor, MatchesTheCamerasTheSimulatorRendersWith) {
  const std::vector<Override> camera = {{"camera.baseline_m", "0.25"},
                                        {"camera.height_m", "0.7"},
                                        {"camera.width_px", "64"},
                                        {"camera.height_px", "48"}};
  const Scenario sc = LoadScenario(SALSA_SOURCE_DIR "/scenes/three_rooms/quick.yaml", camera);
  sim::World world = LoadWorld(sc, false);
  const stereo::StereoRig rig = RigFor(world);
  EXPECT_DOUBLE_EQ(rig.baseline_m, 0.25);
  const sim::Pose2D pose{sc.robot.start.x_m + 0.3, sc.robot.start.y_m - 0.2, 0.9};
  world.SetRobotPose(pose);
  const sim::StereoFrame f = world.RenderStereo();
  Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();
  T_world_robot.linear() =
      Eigen::AngleAxisd(pose.theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_robot.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, 0.0);
  const Eigen::Isometry3d left = T_world_robot * rig.T_robot_left_camera;
  EXPECT_TRUE(left.translation().isApprox(f.T_world_left_camera.translation(), 1e-9));
  EXPECT_TRUE(left.linear().isApprox(f.T_world_left_camera.linear(), 1e-9));
  EXPECT_NEAR(left.translation().z(), 0.7, 1e-12);
  // The right camera: the left one moved by the rig's baseline along its x axis.
  const Eigen::Vector3d right = left * Eigen::Vector3d(rig.baseline_m, 0.0, 0.0);
  EXPECT_TRUE(right.isApprox(f.T_world_right_camera.translation(), 1e-9));
}

}  // namespace
}  // namespace salsa::harness
