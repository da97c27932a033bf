// Options: defaults are valid, each broken field is named, derived values.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/camera_options.h"
#include "sim/drive_options.h"
#include "sim/laser_options.h"
#include "sim/odometry_options.h"
#include "sim/world.h"

namespace salsa::sim {
namespace {

TEST(SimOptions, DefaultsAreValid) {
  EXPECT_EQ(StereoCameraOptions{}.Validate(), std::nullopt);
  EXPECT_EQ(LaserOptions{}.Validate(), std::nullopt);
  EXPECT_EQ(OdometryOptions{}.Validate(), std::nullopt);
  EXPECT_EQ(DriveOptions{}.Validate(), std::nullopt);
  EXPECT_EQ(WorldOptions{}.Validate(), std::nullopt);
  EXPECT_EQ(
      ValidateSensorRates(DriveOptions{}, StereoCameraOptions{}.rate_hz, LaserOptions{}.rate_hz),
      std::nullopt);
}

TEST(SimOptions, CameraValidationNamesTheBrokenField) {
  StereoCameraOptions c;
  c.width_px = 0;
  EXPECT_EQ(c.Validate(), "camera.width_px must be in [1, 4096] (got 0)");
  c = {};
  c.height_px = 5000;
  EXPECT_EQ(c.Validate(), "camera.height_px must be in [1, 4096] (got 5000)");
  c = {};
  c.fovy_deg = 179;
  EXPECT_EQ(c.Validate(), "camera.fovy_deg must be in (1, 179) (got 179)");
  c = {};
  c.baseline_m = 0;
  EXPECT_EQ(c.Validate(), "camera.baseline_m must be in (0, 10] (got 0)");
  c = {};
  c.height_m = -1;
  EXPECT_EQ(c.Validate(), "camera.height_m must be in (0, 10] (got -1)");
  c = {};
  c.rate_hz = NAN;
  EXPECT_NE(c.Validate()->find("camera.rate_hz"), std::string::npos);
}

TEST(SimOptions, LaserOdometryAndDriveValidationNameTheBrokenField) {
  LaserOptions l;
  l.beams = 0;
  EXPECT_EQ(l.Validate(), "laser.beams must be in [1, 100000] (got 0)");
  l = {};
  l.fov_deg = 361;
  EXPECT_EQ(l.Validate(), "laser.fov_deg must be in (0, 360] (got 361)");
  l = {};
  l.range_noise_m = -0.1;
  EXPECT_EQ(l.Validate(), "laser.range_noise_m must be in [0, 10] (got -0.1)");
  l = {};
  l.max_range_m = 0;
  EXPECT_EQ(l.Validate(), "laser.max_range_m must be in (0, 1000] (got 0)");
  OdometryOptions o;
  o.alpha3 = -1;
  EXPECT_EQ(o.Validate(), "odometry.alpha3 must be in [0, 1] (got -1)");
  o = {};
  o.scale_error = 0.5;
  EXPECT_EQ(o.Validate(), "odometry.scale_error must be in (-0.5, 0.5) (got 0.5)");
  DriveOptions d;
  d.tick_hz = 0;
  EXPECT_EQ(d.Validate(), "drive.tick_hz must be in (0, 10000] (got 0)");
  d = {};
  d.speed_mps = -0.4;
  EXPECT_EQ(d.Validate(), "drive.speed_mps must be in [0.001, 10] (got -0.4)");
  WorldOptions w;
  w.laser.height_m = 0;
  EXPECT_EQ(w.Validate(), "laser.height_m must be in (0, 10] (got 0)");
}

TEST(SimOptions, IntrinsicsFollowFromFieldOfView) {
  StereoCameraOptions c;
  const CameraIntrinsics k = c.Intrinsics();
  EXPECT_NEAR(k.fy, 240.0 / std::tan(M_PI / 6), 1e-9);
  EXPECT_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
}

TEST(SimOptions, SensorRatesMustDivideTheTickRate) {
  EXPECT_EQ(TicksPerSample(50, 5), 10);
  EXPECT_EQ(TicksPerSample(50, 10), 5);
  EXPECT_EQ(TicksPerSample(50, 50), 1);
  EXPECT_EQ(TicksPerSample(50, 7), std::nullopt);
  EXPECT_EQ(TicksPerSample(50, 100), std::nullopt);
  EXPECT_EQ(ValidateSensorRates(DriveOptions{}, 7, 10),
            "camera.rate_hz must divide drive.tick_hz = 50 into whole ticks (got 7)");
  EXPECT_EQ(ValidateSensorRates(DriveOptions{}, 5, 20),
            "laser.rate_hz must divide drive.tick_hz = 50 into whole ticks (got 20)");
}

TEST(SimOptions, LaserAnglesCoverTheFieldOfView) {
  LaserOptions full;
  EXPECT_DOUBLE_EQ(full.AngleMinRad(), -M_PI);
  EXPECT_DOUBLE_EQ(full.AngleIncrementRad(), 2 * M_PI / 361);
  LaserOptions half;
  half.fov_deg = 90;
  half.beams = 91;
  EXPECT_DOUBLE_EQ(half.AngleMinRad(), -M_PI / 4);
  EXPECT_NEAR(half.AngleIncrementRad(), M_PI / 180, 1e-15);
  LaserOptions one;
  one.beams = 1;
  one.fov_deg = 10;
  EXPECT_EQ(one.AngleMinRad(), 0.0);
  EXPECT_EQ(one.AngleIncrementRad(), 0.0);
}

}  // namespace
}  // namespace salsa::sim
