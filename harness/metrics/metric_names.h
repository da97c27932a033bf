// The names of every metric report.json carries, so a scenario's thresholds
// can be checked against them before anything runs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace salsa::harness {

// Every metric name report.json may carry, in the order the report lists them
// (trajectory, odometry, landmarks, associations, detection, stereo, map,
// consistency, timing). Each name carries its unit (`_m`, `_deg`, `_frac`,
// `_per_m`) or is a count or a ratio in [0, 1].
const std::vector<std::string>& KnownMetricNames();

// True when `name` is in KnownMetricNames().
bool IsKnownMetric(std::string_view name);

// The metrics that come from timing (wall clock), not from the simulation:
// report.json writes them under `timing`, and they are the only ones that may
// differ between two runs of the same scenario and seed.
const std::vector<std::string>& TimingMetricNames();

bool IsTimingMetric(std::string_view name);

}  // namespace salsa::harness
