// A square loop for the loop-closure and smoother tests: the robot drives an 8 m
// square with a narrow forward field of view, so the landmarks of the first side are
// seen again only when it comes back; descriptors do the association.
#pragma once

#include <vector>

#include "core/slam/ekf_slam.h"
#include "synthetic_world.h"

namespace salsa::slam::testing {

struct LoopRun {
  SyntheticWorld world;
  std::vector<Pose2> truth;        // node 0 (start) .. node K, one per Predict
  std::vector<int> frame_of_node;  // Update frame that follows Predict k (node k)
  std::vector<LoopClosureEvent> closures;
  std::vector<double> error_before_frame;  // position error before each frame's update
  std::vector<double> error_after_frame;   // ... after it
};

inline std::vector<OdometryIncrement> SquareLoopIncrements(double side_m, double step_m,
                                                           double extra_m) {
  const std::vector<Eigen::Vector2d> corners{
      {side_m, 0}, {side_m, side_m}, {0, side_m}, {0, 0}, {extra_m, 0}};
  std::vector<OdometryIncrement> out;
  Pose2 p{0, 0, 0};
  for (const Eigen::Vector2d& c : corners) {
    const double heading = std::atan2(c.y() - p.y_m, c.x() - p.x_m);
    double turn = geometry::WrapAngle(heading - p.theta_rad);
    const double max_turn = geometry::DegToRad(10.0);
    while (std::abs(turn) > 1e-9) {
      const double t = std::clamp(turn, -max_turn, max_turn);
      out.push_back({t, 0.0, 0.0});
      p.theta_rad = geometry::WrapAngle(p.theta_rad + t);
      turn -= t;
    }
    const double dist = (c - p.translation()).norm();
    const int n = std::max(1, static_cast<int>(std::round(dist / step_m)));
    for (int i = 0; i < n; ++i) {
      const OdometryIncrement u{0.0, dist / n, 0.0};
      out.push_back(u);
      p = geometry::ApplyIncrement(p, u);
    }
  }
  return out;
}

// Landmarks every 1 m on lines 1.5 m outside and inside the square (60 in all).
inline SyntheticWorld SquareWorld(double side_m, sim::GaussianStream& rng) {
  SyntheticWorld w;
  auto add = [&](double x, double y) {
    for (const Eigen::Vector2d& l : w.landmarks_m) {
      if ((l - Eigen::Vector2d(x, y)).norm() < 1e-6) return;  // inner corners repeat
    }
    w.landmarks_m.emplace_back(x, y);
    w.descriptors.push_back(RandomDescriptors(12, rng));
  };
  for (double s = 0.5; s < side_m; s += 1.0) {
    for (double off : {-1.5, 1.5}) {
      add(s, off);
      add(side_m + off, s);
      add(s, side_m + off);
      add(off, s);
    }
  }
  w.max_range_m = 4.0;
  w.half_fov_rad = geometry::DegToRad(35.0);
  return w;
}

inline SlamOptions LoopOptions() {
  SlamOptions o;
  // This world's odometry noise is the alpha model alone (NoisyOdometry samples the
  // filter's own Q), so the rate-independent terms are off.
  o.ekf = {.alpha1 = 0.02,
           .alpha2 = 0.002,
           .alpha3 = 0.01,
           .alpha4 = 0.0005,
           .trans_var_per_m = 0.0,
           .rot_var_per_m = 0.0,
           .rot_var_per_rad = 0.0};
  o.loop_min_travel_m = 10.0;
  return o;
}

inline LoopRun RunSquareLoop(std::uint64_t seed, EkfSlam& slam) {
  sim::GaussianStream world_rng(sim::DeriveSeed(seed, "world"));
  sim::GaussianStream odo_rng(sim::DeriveSeed(seed, "odometry"));
  sim::GaussianStream sensor_rng(sim::DeriveSeed(seed, "sensor"));
  const double side = 8.0;
  LoopRun run;
  run.world = SquareWorld(side, world_rng);
  const SyntheticWorld& world = run.world;
  Pose2 truth = slam.pose();
  run.truth.push_back(truth);
  auto err = [&] { return (slam.pose().translation() - truth.translation()).norm(); };
  run.error_before_frame.push_back(err());
  run.frame_of_node.push_back(slam.frame_count());
  slam.Update(world.Observe(truth, sensor_rng, nullptr));
  run.error_after_frame.push_back(err());
  for (const OdometryIncrement& u : SquareLoopIncrements(side, 0.1, 3.0)) {
    truth = geometry::ApplyIncrement(truth, u);
    slam.Predict(NoisyOdometry(u, slam.options().ekf, odo_rng));
    run.truth.push_back(truth);
    run.frame_of_node.push_back(slam.frame_count());
    run.error_before_frame.push_back(err());
    const UpdateSummary s = slam.Update(world.Observe(truth, sensor_rng, nullptr));
    run.error_after_frame.push_back(err());
    run.closures.insert(run.closures.end(), s.loop_closures.begin(), s.loop_closures.end());
  }
  return run;
}

}  // namespace salsa::slam::testing
