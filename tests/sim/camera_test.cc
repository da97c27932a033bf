// Stereo rendering: projection, disparity, depth, masks, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace salsa::sim {
namespace {

using testing::kBoxRoom;
using testing::WriteScene;

class CameraTest : public testing::StrictMujocoTest {};

// Pixel (u, v) of a world point in a camera (OpenCV axes), or nullopt when behind it.
std::optional<cv::Point2d> Project(const Eigen::Isometry3d& T_world_camera,
                                   const CameraIntrinsics& k, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = T_world_camera.inverse() * p_world;
  if (p.z() <= 0) return std::nullopt;
  return cv::Point2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy);
}

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  const std::size_t n = a.total() * a.elemSize();
  return std::memcmp(a.data, b.data, n) == 0;
}

TEST_F(CameraTest, FeatureCentreProjectsOntoItsOwnMaskPixel) {
  World world = World::Load(WriteScene("projection", kBoxRoom), WorldOptions{});
  const CameraIntrinsics k = world.intrinsics();
  struct Case {
    Pose2D pose;
    int feature;
  } cases[] = {{{0, 0, 0}, 0},        {{0.5, -0.5, 0.3}, 0}, {{-1, 0.5, -0.2}, 0},
               {{0, 0, M_PI / 2}, 1}, {{0.9, -0.6, 2.0}, 1}, {{-0.5, 0.2, 1.2}, 1}};
  for (const Case& c : cases) {
    world.SetRobotPose(c.pose);
    const StereoFrame f = world.RenderStereo();
    const auto uv = Project(f.T_world_left_camera, k, world.features()[c.feature].position_world);
    ASSERT_TRUE(uv) << "pose " << c.pose.x_m << "," << c.pose.y_m << "," << c.pose.theta_rad;
    const int u = static_cast<int>(std::lround(uv->x)), v = static_cast<int>(std::lround(uv->y));
    ASSERT_TRUE(u >= 0 && v >= 0 && u < f.object_ids.cols && v < f.object_ids.rows);
    EXPECT_EQ(f.object_ids.at<int>(v, u), c.feature) << "pose theta " << c.pose.theta_rad;
    bool listed = false;
    for (const VisibleObject& o : f.visible) listed = listed || o.feature_index == c.feature;
    EXPECT_TRUE(listed);
  }
}

TEST_F(CameraTest, CameraPosesAreRectifiedAlongCameraX) {
  WorldOptions o;
  o.camera.baseline_m = 0.2;
  World world = World::Load(WriteScene("rectified", kBoxRoom), o);
  world.SetRobotPose({0.3, -0.2, 0.7});
  const StereoFrame f = world.RenderStereo();
  const Eigen::Isometry3d T_left_right = f.T_world_left_camera.inverse() * f.T_world_right_camera;
  EXPECT_TRUE(T_left_right.linear().isIdentity(1e-12));
  EXPECT_TRUE(T_left_right.translation().isApprox(Eigen::Vector3d(0.2, 0, 0), 1e-12));
  // Optical axis along robot heading, at the configured height, left camera at +baseline/2 robot y.
  const Eigen::Vector3d z = f.T_world_left_camera.linear().col(2);
  EXPECT_NEAR(z.x(), std::cos(0.7), 1e-12);
  EXPECT_NEAR(z.y(), std::sin(0.7), 1e-12);
  EXPECT_NEAR(f.T_world_left_camera.translation().z(), 1.2, 1e-12);
  EXPECT_NEAR(f.T_world_left_camera.translation().x(), 0.3 - 0.1 * std::sin(0.7), 1e-12);
  EXPECT_NEAR(f.T_world_left_camera.translation().y(), -0.2 + 0.1 * std::cos(0.7), 1e-12);
  EXPECT_LT(f.T_world_left_camera.linear().col(1).dot(Eigen::Vector3d::UnitZ()),
            -0.999);  // image y = world down
}

TEST_F(CameraTest, TheCamerasRenderFromTheirMount) {
  WorldOptions o;
  o.camera.baseline_m = 0.3;
  o.camera.height_m = 0.9;
  World world = World::Load(WriteScene("mount", kBoxRoom), o);
  const StereoMount mount = world.camera_mount();
  EXPECT_DOUBLE_EQ(mount.baseline_m(), 0.3);
  const Pose2D pose{-0.4, 0.6, -2.2};
  world.SetRobotPose(pose);
  const StereoFrame f = world.RenderStereo();
  Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();
  T_world_robot.linear() =
      Eigen::AngleAxisd(pose.theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_robot.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, 0.0);
  for (const auto& [cam, T_world_camera] : {std::pair{mount.left, f.T_world_left_camera},
                                            std::pair{mount.right, f.T_world_right_camera}}) {
    EXPECT_TRUE(
        (T_world_robot * cam.position_robot_m).isApprox(T_world_camera.translation(), 1e-12));
    EXPECT_TRUE(
        (T_world_robot.linear() * cam.R_robot_camera).isApprox(T_world_camera.linear(), 1e-12));
  }
}

TEST_F(CameraTest, DisparityOfPosterCentreIsFocalTimesBaselineOverDepth) {
  World world = World::Load(WriteScene("disparity", kBoxRoom), WorldOptions{});
  const CameraIntrinsics k = world.intrinsics();
  for (const double x : {0.5, -0.3}) {
    world.SetRobotPose({x, 0.0, 0.0});
    const StereoFrame f = world.RenderStereo();
    const double Z = 1.985 - x;  // frontal poster face
    const double expected = k.fx * world.options().camera.baseline_m / Z;
    const auto uv = Project(f.T_world_left_camera, k, {1.985, 0.0, 1.2});
    ASSERT_TRUE(uv);
    cv::Mat left_gray, right_gray;
    cv::cvtColor(f.left_bgr, left_gray, cv::COLOR_BGR2GRAY);
    cv::cvtColor(f.right_bgr, right_gray, cv::COLOR_BGR2GRAY);
    // Wide enough to hold the whole poster and its edges: the checker alone repeats.
    const int half_w = 75, half_h = 15;
    const cv::Rect patch(static_cast<int>(uv->x) - half_w, static_cast<int>(uv->y) - half_h,
                         2 * half_w + 1, 2 * half_h + 1);
    const int search = 80;
    const cv::Rect strip(patch.x - search, patch.y - 3, patch.width + search, patch.height + 6);
    cv::Mat score;
    cv::matchTemplate(right_gray(strip), left_gray(patch), score, cv::TM_SQDIFF);
    cv::Point best;
    cv::minMaxLoc(score, nullptr, nullptr, &best, nullptr);
    EXPECT_EQ(best.y, 3) << "rows must align in a rectified pair";
    ASSERT_TRUE(best.x > 0 && best.x + 1 < score.cols);
    const double s0 = score.at<float>(best.y, best.x - 1), s1 = score.at<float>(best.y, best.x),
                 s2 = score.at<float>(best.y, best.x + 1);
    const double sub = best.x + 0.5 * (s0 - s2) / (s0 - 2 * s1 + s2);
    const double disparity = patch.x - (strip.x + sub);
    EXPECT_NEAR(disparity, expected, 0.5) << "x " << x;
  }
}

TEST_F(CameraTest, LinearisedDepthMatchesRayAlongOpticalAxis) {
  WorldOptions o;
  o.camera.width_px = 161;  // odd sizes put the principal point on a pixel centre
  o.camera.height_px = 121;
  o.laser.beams = 1;
  o.laser.fov_deg = 1;
  o.laser.height_m = o.camera.height_m;
  World world = World::Load(WriteScene("depth", kBoxRoom), o);
  for (const Pose2D pose : {Pose2D{0, 0, 0}, Pose2D{0.3, -0.4, 0.5}, Pose2D{-0.7, 1.1, 2.5},
                            Pose2D{1.2, 0.3, -1.9}, Pose2D{-1.5, -1.5, 0.8}}) {
    world.SetRobotPose(pose);
    const StereoFrame f = world.RenderStereo();
    const double depth = f.depth_m.at<float>(60, 80);
    // The laser with its origin at the left camera's centre, along the same axis.
    const Eigen::Vector3d c = f.T_world_left_camera.translation();
    world.SetRobotPose({c.x(), c.y(), pose.theta_rad});
    const LaserScan scan = world.CastLaserNoiseFree();
    ASSERT_TRUE(scan.Hit(0));
    EXPECT_NEAR(depth, scan.truth_ranges_m[0], 1e-3)
        << pose.x_m << "," << pose.y_m << "," << pose.theta_rad;
  }
}

TEST_F(CameraTest, ClosedRoomHasNoBackgroundPixelsSoTheRobotIsNotSeen) {
  World world = World::Load(WriteScene("closed", kBoxRoom), WorldOptions{});
  for (const double theta : {0.0, 1.0, 2.2, -2.7}) {
    world.SetRobotPose({0.2, 0.1, theta});
    const StereoFrame f = world.RenderStereo();
    EXPECT_EQ(cv::countNonZero(f.object_ids == kNone), 0) << theta;
    EXPECT_EQ(cv::countNonZero(f.depth_m == std::numeric_limits<float>::infinity()), 0);
  }
}

TEST_F(CameraTest, MaskSeparatesFloorWallsAndFeatures) {
  World world = World::Load(WriteScene("classes", kBoxRoom), WorldOptions{});
  world.SetRobotPose({-1.8, 0.3, 0.0});
  const StereoFrame f = world.RenderStereo();
  EXPECT_EQ(f.object_ids.at<int>(f.object_ids.rows - 1, 320), kFloor);
  EXPECT_EQ(f.object_ids.at<int>(100, 5), kWall);
  EXPECT_GT(cv::countNonZero(f.object_ids == 0), 100);
  // The floor is below the camera, at depth > camera height / tan(30 deg) along the axis.
  EXPECT_GT(f.depth_m.at<float>(f.object_ids.rows - 1, 320), 2.0);
}

// geom_ids names the geom behind each pixel, agreeing with object_ids: a
// feature pixel's geom has that feature's class, a wall pixel's a wall's.
TEST_F(CameraTest, GeomIdsNameTheGeomBehindEachPixel) {
  World world = World::Load(WriteScene("geoms", kBoxRoom), WorldOptions{});
  world.SetRobotPose({-1.8, 0.3, 0.0});
  const StereoFrame f = world.RenderStereo();
  ASSERT_EQ(f.geom_ids.size(), f.object_ids.size());
  ASSERT_EQ(f.geom_ids.type(), CV_32S);
  int checked = 0;
  for (int v = 0; v < f.geom_ids.rows; v += 7) {
    for (int u = 0; u < f.geom_ids.cols; u += 7) {
      const int geom = f.geom_ids.at<int>(v, u), cls = f.object_ids.at<int>(v, u);
      if (cls == kNone) {
        EXPECT_EQ(geom, -1);
        continue;
      }
      ASSERT_GE(geom, 0) << u << "," << v;
      EXPECT_EQ(world.GeomClass(geom), cls) << world.GeomName(geom);
      if (cls >= 0) {
        EXPECT_EQ(world.GeomRootBodyName(geom), world.features()[cls].body_name);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  const int wall_geom = f.geom_ids.at<int>(100, 5);
  EXPECT_EQ(world.GeomRootBodyName(wall_geom), "world");  // walls are worldbody geoms here
  EXPECT_THROW(world.GeomRootBodyName(-1), std::out_of_range);
}

TEST_F(CameraTest, VisibleObjectReportsAreaBoxAndFractionInsideImage) {
  World world = World::Load(WriteScene("fraction", kBoxRoom), WorldOptions{});
  world.SetRobotPose({0.0, 0.0, 0.0});
  StereoFrame f = world.RenderStereo();
  ASSERT_EQ(f.visible.size(), 1u);
  EXPECT_EQ(f.visible[0].feature_index, 0);
  EXPECT_NEAR(f.visible[0].in_image_fraction, 1.0, 1e-9);
  EXPECT_NEAR(f.visible[0].depth_m, 1.99, 1e-9);
  EXPECT_NEAR(f.visible[0].bbox_px.width, 0.6 * world.intrinsics().fx / 1.985, 2.0);
  EXPECT_NEAR(f.visible[0].pixel_area, f.visible[0].bbox_px.area(),
              f.visible[0].bbox_px.area() * 0.02);
  // Camera at y = 0.66, 0.985 m from the poster: about y in [-0.10, 0.3] of [-0.3, 0.3] is in view.
  world.SetRobotPose({1.0, 0.6, 0.0});
  f = world.RenderStereo();
  ASSERT_EQ(f.visible.size(), 1u);
  const double half_width_m = 0.985 * (320.0 + 0.5 - 0.5) / world.intrinsics().fx;
  EXPECT_NEAR(f.visible[0].in_image_fraction, (0.3 - (0.66 - half_width_m)) / 0.6, 0.03);
}

TEST_F(CameraTest, RendersAreByteIdenticalForTheSamePose) {
  World world = World::Load(WriteScene("determinism", kBoxRoom), WorldOptions{});
  const Pose2D pose{0.4, -0.3, 0.35};
  world.SetRobotPose(pose);
  const StereoFrame a = world.RenderStereo();
  const StereoFrame b = world.RenderStereo();
  world.SetRobotPose({-1, 1, 2});
  world.RenderStereo();
  world.SetRobotPose(pose);
  const StereoFrame c = world.RenderStereo();
  for (const StereoFrame* x : {&b, &c}) {
    EXPECT_TRUE(SameBytes(a.left_bgr, x->left_bgr));
    EXPECT_TRUE(SameBytes(a.right_bgr, x->right_bgr));
    EXPECT_TRUE(SameBytes(a.depth_m, x->depth_m));
    EXPECT_TRUE(SameBytes(a.object_ids, x->object_ids));
  }
  EXPECT_FALSE(SameBytes(a.left_bgr, a.right_bgr));
}

}  // namespace
}  // namespace salsa::sim
