// Path following for the kinematic robot. Strategy: for each waypoint, turn in
// place (shortest way, at turn_rate_dps; a half turn, exactly pi, clockwise) to
// face it, then drive straight to it (at speed_mps). Each tick advances exactly 1/tick_hz seconds
// of this motion, carrying over from one phase to the next inside a tick, so the robot moves at
// constant speed; segment ends snap exactly onto the waypoint and headings onto
// the segment direction, so no error accumulates. The last pose is the last
// waypoint exactly (a loop whose last waypoint is the start returns to it).
// Waypoints that coincide with the current position are skipped.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/drive_options.h"
#include "sim/pose.h"

namespace salsa::sim {

struct Waypoint {
  double x_m = 0.0;  // world x, metres
  double y_m = 0.0;  // world y, metres
};

class PathDriver {
 public:
  // options must be valid (asserted).
  PathDriver(const Pose2D& start, std::vector<Waypoint> waypoints, const DriveOptions& options);

  // True when the last waypoint has been reached (no more ticks to take).
  bool Done() const;
  // Advances one tick and returns the pose at its end. Calling it when Done()
  // returns the final pose again (an idle tick).
  Pose2D Step();

  Pose2D pose() const { return pose_; }
  std::int64_t tick() const { return tick_; }                  // ticks taken so far
  double time_s() const { return tick_ / options_.tick_hz; }   // tick() / tick_hz
  double distance_travelled_m() const { return distance_m_; }  // path length so far
  double turned_rad() const { return turned_rad_; }            // |rotation| so far
  std::size_t next_waypoint() const { return next_; }  // index of the waypoint being approached

 private:
  // Moves for at most budget_s seconds; returns the time not used.
  double Advance(double budget_s);

  DriveOptions options_;
  std::vector<Waypoint> waypoints_;
  Pose2D pose_;
  std::size_t next_ = 0;
  bool facing_ = false;  // turned towards waypoints_[next_] already
  std::int64_t tick_ = 0;
  double distance_m_ = 0.0;
  double turned_rad_ = 0.0;
  Waypoint segment_start_;
  double segment_done_m_ = 0.0;
};

// Every pose of a whole drive: element 0 is the start (tick 0), element k the
// pose after tick k; the last element is the last waypoint.
std::vector<Pose2D> DriveTrajectory(const Pose2D& start, const std::vector<Waypoint>& waypoints,
                                    const DriveOptions& options);

}  // namespace salsa::sim
