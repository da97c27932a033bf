// GridOptions: the log-odds occupancy grid's cell size, update weights and thresholds.
#pragma once

#include <optional>
#include <string>

namespace salsa::mapping {

struct GridOptions {
  double cell_m = 0.1;               // side of a square cell, metres
  double margin_m = 0.5;             // added around the world's bounds on every side, metres
  double log_odds_hit = 0.847;       // added to the hit cell per scan; ln(0.7/0.3)
  double log_odds_miss = -0.405;     // added to a traversed cell per scan; ln(0.4/0.6)
  double log_odds_min = -2.0;        // clamp, log-odds (p ≈ 0.12)
  double log_odds_max = 3.5;         // clamp, log-odds (p ≈ 0.97)
  double occupied_threshold = 0.65;  // occupied when p > this (ROS map_server occupied_thresh)
  double free_threshold = 0.196;     // free when p < this (ROS map_server free_thresh)
  bool update_cell_once_per_scan =
      true;                        // a cell changes at most once per scan; a hit beats a miss
  bool clear_on_no_return = true;  // a no-return beam clears free space out to max range

  // nullopt when valid, otherwise a message naming the first broken field.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::mapping
