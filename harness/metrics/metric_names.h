// The names of every metric report.json carries, and of the timing values a
// threshold may name, so a scenario's thresholds can be checked against them
// before anything runs.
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

// Every metric name report.json may carry under `metrics`, in the order the
// report lists them (trajectory, odometry, landmarks, associations, detection,
// stereo, map, consistency). Each name carries its unit (`_m`, `_deg`, `_frac`,
// `_per_m`) or is a count or a ratio in [0, 1]. A metric is a pure function of
// (scenario, seed): nothing from the wall clock is one.
const std::vector<std::string>& KnownMetricNames();

// True when `name` is in KnownMetricNames().
bool IsKnownMetric(std::string_view name);

// True for a metric where more is better (precision, recall, fractions within
// bounds, objects mapped, loop closures, correct associations, and
// timing.real_time_factor: faster); false where
// less is better (errors, false or duplicate landmarks, doubled walls).
// nees_pose_mean is best at 3 and counts as lower-is-better only for
// comparisons of over-confident filters.
bool MetricHigherIsBetter(std::string_view name);

// The values from the wall clock that a threshold may name besides the
// metrics: `timing.<key>`, report.json's timing.<key>. They are the only
// numbers that may differ between two runs of one scenario and seed, so they
// are never in `metrics`.
const std::vector<MetricInfo>& TimingMetrics();
inline constexpr std::string_view kTimingMetricPrefix = "timing.";

// True for a name in TimingMetrics(), or for its bare key (`real_time_factor`),
// the name it had when it was also in `metrics`: scenario files and older
// reports still use it.
bool IsTimingMetric(std::string_view name);

// The name a threshold on `name` is checked and reported under: a timing
// metric's bare key becomes `timing.<key>`; any other name stays as it is.
std::string ThresholdMetricName(std::string_view name);

}  // namespace salsa::harness
