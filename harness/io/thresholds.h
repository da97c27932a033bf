// A scenario's pass/fail criteria: bounds on named metrics.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace salsa::harness {

// `metric` must satisfy min <= value <= max (each bound optional, at least one
// given). Bounds are inclusive: a value equal to its bound passes.
struct Threshold {
  std::string metric;
  std::optional<double> min;
  std::optional<double> max;

  // nullopt when the bounds make a threshold, else what is wrong with them:
  // "needs min or max", "min is greater than max". The scenario loader checks
  // this (and the metric's name) where it reads the file.
  std::optional<std::string> Validate() const;
};

// One missed bound.
struct Failure {
  std::string metric;
  double value = 0.0;   // NaN when the metric was undefined for the run
  double bound = 0.0;   // the bound it missed
  bool is_max = true;   // bound was a max (value too high) or a min (too low)
  std::string message;  // "ate_rmse_m 0.1234 > 0.1"; "detection_recall 0.5 < 0.8";
                        // "landmark_rmse_m nan (undefined), must be <= 0.1"
};

// The failures, in threshold order; empty when every bound holds. A NaN value
// (an undefined metric) never passes: it fails once, against the max if there
// is one. Numbers in messages are "%.4g". Every threshold must be valid
// (Validate(), asserted). Throws std::invalid_argument naming the metric when a
// threshold names a metric absent from `metrics`.
std::vector<Failure> CheckThresholds(const std::map<std::string, double>& metrics,
                                     const std::vector<Threshold>& thresholds);

// "<= 0.1", ">= 0.8", "in [0.2, 0.9]" (numbers "%.4g"); for messages and tables.
std::string DescribeBound(const Threshold& threshold);

}  // namespace salsa::harness
