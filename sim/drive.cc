#include "sim/drive.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "core/geometry/angles.h"

namespace salsa::sim {
namespace {
constexpr double kArrived_m = 1e-12;  // waypoints closer than this count as reached
}  // namespace

PathDriver::PathDriver(const Pose2D& start, std::vector<Waypoint> waypoints,
                       const DriveOptions& options)
    : options_(options), waypoints_(std::move(waypoints)), pose_(start) {
  assert(!options_.Validate());
  segment_start_ = {start.x_m, start.y_m};
}

bool PathDriver::Done() const {
  return next_ >= waypoints_.size();
}

Pose2D PathDriver::Step() {
  double budget_s = 1.0 / options_.tick_hz;
  while (budget_s > 0.0 && !Done()) budget_s = Advance(budget_s);
  ++tick_;
  return pose_;
}

double PathDriver::Advance(double budget_s) {
  const Waypoint& goal = waypoints_[next_];
  const double dx = goal.x_m - segment_start_.x_m;
  const double dy = goal.y_m - segment_start_.y_m;
  const double length = std::hypot(dx, dy);
  if (length < kArrived_m) {  // already there: skip without turning
    ++next_;
    facing_ = false;
    return budget_s;
  }
  const double heading = std::atan2(dy, dx);
  if (!facing_) {
    double remaining = geometry::WrapAngle(heading - pose_.theta_rad);
    if (remaining == geometry::kPi) remaining = -geometry::kPi;  // a half turn goes clockwise
    const double rate = options_.turn_rate_dps * std::numbers::pi / 180.0;
    const double need_s = std::abs(remaining) / rate;
    if (need_s <= budget_s) {
      turned_rad_ += std::abs(remaining);
      pose_.theta_rad = heading;  // snap exactly onto the segment direction
      facing_ = true;
      segment_done_m_ = 0.0;
      return budget_s - need_s;
    }
    const double turn = std::copysign(rate * budget_s, remaining);
    turned_rad_ += std::abs(turn);
    pose_.theta_rad = geometry::WrapAngle(pose_.theta_rad + turn);
    return 0.0;
  }
  const double left_m = length - segment_done_m_;
  const double need_s = left_m / options_.speed_mps;
  if (need_s <= budget_s) {
    distance_m_ += left_m;
    pose_.x_m = goal.x_m;  // snap exactly onto the waypoint
    pose_.y_m = goal.y_m;
    segment_start_ = goal;
    ++next_;
    facing_ = false;
    return budget_s - need_s;
  }
  const double step_m = options_.speed_mps * budget_s;
  segment_done_m_ += step_m;
  distance_m_ += step_m;
  // Position from the segment start, not incrementally, so no error builds up.
  pose_.x_m = segment_start_.x_m + segment_done_m_ * std::cos(heading);
  pose_.y_m = segment_start_.y_m + segment_done_m_ * std::sin(heading);
  return 0.0;
}

std::vector<Pose2D> DriveTrajectory(const Pose2D& start, const std::vector<Waypoint>& waypoints,
                                    const DriveOptions& options) {
  PathDriver driver(start, waypoints, options);
  std::vector<Pose2D> poses{start};
  while (!driver.Done()) poses.push_back(driver.Step());
  return poses;
}

}  // namespace salsa::sim
