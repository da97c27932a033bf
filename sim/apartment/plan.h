// The loop path of a generated apartment: planned on an occupancy grid of the
// generated geometry (5 cm cells, everything the robot could touch, inflated by
// its radius and a margin), through the rooms in a tour that follows the room
// graph's longest cycle, then reduced to waypoints by line of sight.
#pragma once

#include <string>
#include <vector>

#include "sim/apartment/apartment.h"
#include "sim/apartment/rng.h"

namespace salsa::sim::apartment {

inline constexpr double kRobotRadiusM = 0.2;     // the scenario default robot.radius_m
inline constexpr double kPlanClearanceM = 0.4;   // A* keeps this far from anything
inline constexpr double kLineClearanceM = 0.32;  // a reduced segment keeps this far

// Fills a->cycle, tour, start (heading 0: the caller turns it), path and
// path_length_m. False (and *why) when no path can be planned or its length is
// outside [path_min_m, path_max_m].
bool PlanLoop(Rng& rng, Apartment* a, std::string* why);

// The clearance (metres) of a world point from every obstacle of the plan grid;
// 0 inside one. For tests and the start heading.
class ClearanceMap {
 public:
  explicit ClearanceMap(const Apartment& a);
  double At(double x, double y) const;
  // True when every point of the segment keeps `clearance` metres.
  bool SegmentClear(double x0, double y0, double x1, double y1, double clearance) const;

  double cell() const { return cell_; }
  int width() const { return w_; }
  int height() const { return h_; }
  double ox() const { return ox_; }
  double oy() const { return oy_; }
  double AtCell(int ix, int iy) const { return dist_[static_cast<std::size_t>(iy) * w_ + ix]; }

 private:
  double cell_ = 0.05, ox_ = 0, oy_ = 0;
  int w_ = 0, h_ = 0;
  std::vector<float> dist_;  // metres to the nearest occupied cell
};

}  // namespace salsa::sim::apartment
