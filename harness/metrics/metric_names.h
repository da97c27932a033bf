// The names of every metric report.json carries, so a scenario's thresholds
// can be checked against them before anything runs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace salsa::harness {

// A metric and what it means, in one line (`salsa run --help` lists them).
struct MetricInfo {
  std::string name;
  std::string meaning;
};
const std::vector<MetricInfo>& KnownMetrics();

// Every metric name report.json may carry, in the order the report lists them
// (trajectory, odometry, landmarks, associations, detection, stereo, map,
// consistency, timing). Each name carries its unit (`_m`, `_deg`, `_frac`,
// `_per_m`) or is a count or a ratio in [0, 1].
const std::vector<std::string>& KnownMetricNames();

// True when `name` is in KnownMetricNames().
bool IsKnownMetric(std::string_view name);

// True for a metric where more is better (precision, recall, fractions within
// bounds, objects mapped, loop closures, correct associations, real-time
// factor); false where less is better (errors, false or duplicate landmarks,
// doubled walls). nees_pose_mean is best at 3 and counts as lower-is-better
// only for comparisons of over-confident filters.
bool MetricHigherIsBetter(std::string_view name);

// The metrics that come from timing (wall clock), not from the simulation:
// report.json writes them under `timing`, and they are the only ones that may
// differ between two runs of the same scenario and seed.
const std::vector<std::string>& TimingMetricNames();

bool IsTimingMetric(std::string_view name);

}  // namespace salsa::harness
