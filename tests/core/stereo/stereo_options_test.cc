#include "core/stereo/stereo_options.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/stereo/stereo_rig.h"

namespace salsa::stereo {
namespace {

bool Names(const std::optional<std::string>& error, const std::string& field) {
  return error.has_value() && error->find(field) != std::string::npos;
}

TEST(StereoOptions, DefaultsAreValid) {
  EXPECT_FALSE(StereoOptions{}.Validate().has_value());
  EXPECT_FALSE(StereoRig{}.Validate().has_value());
}

TEST(StereoOptions, DefaultsFollowThePaperNotes) {
  const StereoOptions o;
  EXPECT_DOUBLE_EQ(o.max_row_diff_px, 1.5);
  EXPECT_DOUBLE_EQ(o.ratio_test, 0.8);
  EXPECT_EQ(o.min_stereo_matches, 3);
  EXPECT_GT(o.min_disparity_px, 0.0);
}

TEST(StereoOptions, ValidateNamesTheBrokenField) {
  StereoOptions o;
  o.min_disparity_px = 0.0;
  EXPECT_TRUE(Names(o.Validate(), "min_disparity_px"));
  o = {};
  o.max_disparity_px = 0.5;
  EXPECT_TRUE(Names(o.Validate(), "max_disparity_px"));
  o = {};
  o.ratio_test = 1.5;
  EXPECT_TRUE(Names(o.Validate(), "ratio_test"));
  o = {};
  o.min_stereo_matches = 0;
  EXPECT_TRUE(Names(o.Validate(), "min_stereo_matches"));
  o = {};
  o.plane_min_matches = 2;
  EXPECT_TRUE(Names(o.Validate(), "plane_min_matches"));
  o = {};
  o.max_range_m = 0.1;
  EXPECT_TRUE(Names(o.Validate(), "max_range_m"));
  o = {};
  o.disparity_sigma_px = -1.0;
  EXPECT_TRUE(Names(o.Validate(), "disparity_sigma_px"));
  o = {};
  o.max_row_diff_px = std::nan("");
  EXPECT_TRUE(Names(o.Validate(), "max_row_diff_px"));
  o = {};
  o.border_margin_px = -2;
  EXPECT_TRUE(Names(o.Validate(), "border_margin_px"));
  o = {};
  o.max_surface_tilt_deg = 91.0;
  EXPECT_TRUE(Names(o.Validate(), "max_surface_tilt_deg"));
  o = {};
  o.max_plane_rms_px = -0.5;
  EXPECT_TRUE(Names(o.Validate(), "max_plane_rms_px"));
  o = {};
  o.region_sigma_px = -1.0;
  EXPECT_TRUE(Names(o.Validate(), "region_sigma_px"));
  o = {};
  o.centroid_offset_weight = std::nan("");
  EXPECT_TRUE(Names(o.Validate(), "centroid_offset_weight"));
}

TEST(StereoRig, ValidateNamesTheBrokenField) {
  StereoRig rig;
  rig.baseline_m = 0.0;
  EXPECT_TRUE(Names(rig.Validate(), "baseline_m"));
  rig = {};
  rig.fx = -1.0;
  EXPECT_TRUE(Names(rig.Validate(), "fx"));
  rig = {};
  rig.T_robot_left_camera.linear() *= 2.0;
  EXPECT_TRUE(Names(rig.Validate(), "T_robot_left_camera"));
}

TEST(StereoRig, ForwardLookingCameraSeesAlongTheRobotsX) {
  const Eigen::Isometry3d T = ForwardLookingCamera({0.1, 0.0, 0.3});
  // Optical axis (camera +z) is the robot's +x; image right (+x) is the robot's right (-y).
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE((T * Eigen::Vector3d(0, 0, 2)).isApprox(Eigen::Vector3d(2.1, 0.0, 0.3)));
}

}  // namespace
}  // namespace salsa::stereo
