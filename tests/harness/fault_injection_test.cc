// Faults in action: the motion faults in SensorLoop, the sensor faults in
// FaultInjector (no world needed for the camera and laser streams).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "harness/fault_injector.h"
#include "harness/scenario.h"
#include "harness/sensor_loop.h"

namespace salsa::harness {
namespace {

// A straight 4 m drive east at 0.4 m/s (10 s, 500 ticks at 50 Hz), with `faults`.
Scenario Straight(const std::string& faults = "", int seed = 3) {
  return ParseScenario("scene: room.xml\nseed: " + std::to_string(seed) +
                           "\nrobot:\n  start: {x_m: 0.0, y_m: 0.0, heading_deg: 0}\n"
                           "path:\n  - [4.0, 0.0]\nodometry: {alpha1: 0, alpha2: 0, alpha3: 0, "
                           "alpha4: 0, scale_error: 0, heading_drift_rad_per_m: 0}\n" +
                           (faults.empty() ? "" : "faults:\n" + faults),
                       "dir/s.yaml");
}

std::vector<Tick> Drive(const Scenario& sc) {
  SensorLoop loop(sc);
  std::vector<Tick> ticks;
  Tick t;
  while (loop.Next(&t)) ticks.push_back(t);
  EXPECT_EQ(static_cast<std::int64_t>(ticks.size()), loop.total_ticks());
  return ticks;
}

TEST(MotionFaults, AKidnapCarriesTheRobotAlongItsPathWithNoOdometry) {
  const Scenario plain = Straight();
  const Scenario kidnapped = Straight("  - {type: kidnap, at_s: 2, carried_s: 3}\n");
  const auto a = Drive(plain), b = Drive(kidnapped);
  ASSERT_EQ(a.size(), 501u);
  ASSERT_EQ(b.size(), 501u - 150u);  // 3 s of path skipped
  EXPECT_EQ(SensorLoop(kidnapped).total_ticks(), 351);
  const Tick& k = b[100];  // t = 2 s: the carry and one tick of driving
  EXPECT_TRUE(k.kidnapped);
  EXPECT_DOUBLE_EQ(k.t_s, 2.0);
  EXPECT_NEAR(k.truth_pose.x_m, a[250].truth_pose.x_m, 1e-12);  // where 5 s would have taken it
  EXPECT_NEAR(k.odometry.dtrans_m, 0.4 / 50, 1e-12);            // the wheels turned one tick
  EXPECT_NEAR(k.truth_increment.dtrans_m, 0.4 / 50 * 151, 1e-9);
  EXPECT_FALSE(b[99].kidnapped);
  EXPECT_FALSE(b[101].kidnapped);
  EXPECT_DOUBLE_EQ(b.back().truth_pose.x_m, 4.0);
  SensorLoop loop(kidnapped);
  Tick t;
  while (loop.Next(&t)) {
  }
  EXPECT_EQ(loop.motion_faults().kidnaps, 1);
}

TEST(MotionFaults, ASpikeChangesOneReadingAndSlipScalesAnInterval) {
  const Scenario sc = Straight(
      "  - {type: odometry_spike, at_s: 1, dtrans_m: 0.25, drot_deg: 10}\n"
      "  - {type: wheel_slip, from_s: 4, to_s: 6, factor: 1.5}\n");
  const auto ticks = Drive(sc);
  const double step = 0.4 / 50;
  EXPECT_NEAR(ticks[50].odometry.dtrans_m, step + 0.25, 1e-12);
  EXPECT_NEAR(ticks[50].odometry.drot1_rad, 10 * M_PI / 180, 1e-12);
  EXPECT_NEAR(ticks[50].truth_increment.dtrans_m, step, 1e-12);
  EXPECT_NEAR(ticks[49].odometry.dtrans_m, step, 1e-12);
  EXPECT_NEAR(ticks[51].odometry.dtrans_m, step, 1e-12);
  EXPECT_NEAR(ticks[199].odometry.dtrans_m, step, 1e-12);
  EXPECT_NEAR(ticks[200].odometry.dtrans_m, 1.5 * step, 1e-12);
  EXPECT_NEAR(ticks[299].odometry.dtrans_m, 1.5 * step, 1e-12);
  EXPECT_NEAR(ticks[300].odometry.dtrans_m, step, 1e-12);
  SensorLoop loop(sc);
  Tick t;
  while (loop.Next(&t)) {
  }
  EXPECT_EQ(loop.motion_faults().odometry_spikes, 1);
  EXPECT_EQ(loop.motion_faults().slip_ticks, 100);
}

sim::StereoFrame Frame(int value) {
  sim::StereoFrame f;
  f.left_bgr = cv::Mat(12, 16, CV_8UC3, cv::Scalar::all(value));
  f.right_bgr = cv::Mat(12, 16, CV_8UC3, cv::Scalar::all(value + 1));
  return f;
}

Tick CameraTick(double t_s, int frame) {
  Tick t;
  t.t_s = t_s;
  t.index = static_cast<std::int64_t>(std::llround(t_s * 50));
  t.camera = true;
  t.camera_frame = frame;
  return t;
}

TEST(FaultInjector, DropoutWithholdsFramesWithoutRenderingThem) {
  const Scenario sc = Straight("  - {type: camera_dropout, from_s: 1, to_s: 2}\n");
  FaultInjector faults(sc);
  int renders = 0;
  auto render = [&] { return Frame(10 * ++renders); };
  EXPECT_TRUE(faults.Camera(CameraTick(0.8, 4), render));
  EXPECT_FALSE(faults.Camera(CameraTick(1.0, 5), render));
  EXPECT_FALSE(faults.Camera(CameraTick(1.8, 9), render));
  EXPECT_TRUE(faults.Camera(CameraTick(2.0, 10), render));
  EXPECT_EQ(renders, 2);
  SensorLoop loop(sc);
  EXPECT_EQ(faults.counts(loop).frames_dropped, 2);
}

TEST(FaultInjector, FrozenFramesHandOnTheLastFrameAgain) {
  const Scenario sc = Straight("  - {type: frozen_frames, from_s: 1, to_s: 2}\n");
  FaultInjector faults(sc);
  int renders = 0;
  auto render = [&] { return Frame(10 * ++renders); };
  const auto before = faults.Camera(CameraTick(0.8, 4), render);
  const auto frozen = faults.Camera(CameraTick(1.2, 6), render);
  const auto after = faults.Camera(CameraTick(2.0, 10), render);
  ASSERT_TRUE(before && frozen && after);
  EXPECT_EQ(cv::norm(frozen->left_bgr, before->left_bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(frozen->right_bgr, before->right_bgr, cv::NORM_INF), 0.0);
  EXPECT_NE(cv::norm(after->left_bgr, before->left_bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(renders, 2);
  EXPECT_EQ(faults.counts(SensorLoop(sc)).frames_frozen, 1);
}

TEST(FaultInjector, ImageNoiseIsSeededByTheScenario) {
  const std::string noise = "  - {type: image_noise, from_s: 0, sigma: 8}\n";
  auto noisy = [&](int seed) {
    const Scenario sc = Straight(noise, seed);
    FaultInjector faults(sc);
    return *faults.Camera(CameraTick(0.0, 0), [] { return Frame(100); });
  };
  const auto a = noisy(3), b = noisy(3), c = noisy(4);
  EXPECT_EQ(cv::norm(a.left_bgr, b.left_bgr, cv::NORM_INF), 0.0);  // same seed, same pixels
  EXPECT_GT(cv::norm(a.left_bgr, c.left_bgr, cv::NORM_INF), 0.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(a.left_bgr, mean, sd);
  EXPECT_NEAR(mean[0], 100, 1.5);
  EXPECT_NEAR(sd[0], 8, 1.5);
}

TEST(FaultInjector, BlurSmoothsAnEdge) {
  const Scenario sc = Straight("  - {type: image_blur, from_s: 0, sigma_px: 2}\n");
  FaultInjector faults(sc);
  const auto f = faults.Camera(CameraTick(0.0, 0), [] {
    sim::StereoFrame s = Frame(0);
    s.left_bgr(cv::Rect(8, 0, 8, 12)).setTo(cv::Scalar::all(200));
    return s;
  });
  const int edge = f->left_bgr.at<cv::Vec3b>(6, 8)[0];
  EXPECT_GT(edge, 20);
  EXPECT_LT(edge, 180);
}

sim::LaserScan Scan(int beams) {
  sim::LaserScan s;
  s.ranges_m.assign(beams, 3.0);
  s.ranges_m[0] = std::nan("");
  s.truth_ranges_m = s.ranges_m;
  s.hit_geom_ids.assign(beams, 1);
  s.max_range_m = 8.0;
  return s;
}

TEST(FaultInjector, LaserDropoutAndSpuriousReturns) {
  const Scenario sc = Straight(
      "  - {type: laser_dropout, from_s: 1, to_s: 2}\n"
      "  - {type: laser_spurious, from_s: 3, fraction: 0.25}\n");
  FaultInjector faults(sc);
  Tick t;
  t.laser = true;
  t.t_s = 1.5;
  EXPECT_FALSE(faults.Laser(t, Scan(10)));
  t.t_s = 2.5;
  const auto clean = faults.Laser(t, Scan(4000));
  ASSERT_TRUE(clean);
  EXPECT_EQ(clean->ranges_m[1], 3.0);
  t.t_s = 3.5;
  const auto spurious = faults.Laser(t, Scan(4000));
  ASSERT_TRUE(spurious);
  int changed = 0;
  for (std::size_t i = 1; i < spurious->ranges_m.size(); ++i) {
    const double r = spurious->ranges_m[i];
    if (r != 3.0) {
      ++changed;
      EXPECT_GE(r, 0.05);
      EXPECT_LE(r, 3.0);  // short of the truth
    }
  }
  EXPECT_NEAR(changed / 4000.0, 0.25, 0.03);
  const FaultCounts c = faults.counts(SensorLoop(sc));
  EXPECT_EQ(c.scans_dropped, 1);
  EXPECT_GE(c.spurious_returns, changed);
  EXPECT_EQ(spurious->truth_ranges_m[1], 3.0);  // the truth stays
}

}  // namespace
}  // namespace salsa::harness
