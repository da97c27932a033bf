// The statistics of a sweep per variant, and its gates.
//
// Per variant, over its trials that ran to a report (exit 0 or 1):
//   every metric: n (finite values), nan (trials where it was undefined), mean,
//   sd, median, p10, p90, min, max, and 95 % percentile-bootstrap intervals of
//   the mean and of the median (stats/bootstrap.h, fixed seed);
//   pass rate: trials meeting their own scenario thresholds / trials planned
//   (a failed or missing trial counts as not passing), with its 95 % Wilson
//   interval;
//   Monte-Carlo ANEES per scenario: for the M trials of one scenario (same
//   scene and path, noise seeds differ), ANEES_k = (1/M) Σ_m NEES_m,k at each
//   tick k of the shortest run, and its time average; both against the 95 %
//   bounds of the mean of M pose NEES (3 dof): χ²(3M) quantiles / M. A tick
//   where a run's covariance is singular (NEES inf: the exactly known start)
//   is left out.
// Timing is left out (report.json keeps it out of `metrics`; a real_time_factor
// that an older report still has there is skipped): a summary is a pure
// function of the trials' results, so the same sweep run anywhere gives the
// same bytes.
//
// A gate's value is its statistic's point value; it holds when the value lies
// within its bounds (NaN never does). `anees_pose.within_chi2_95` holds when
// every scenario's time-averaged ANEES lies within its bounds.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "harness/stats/descriptive.h"
#include "harness/stats/interval.h"
#include "harness/sweep_results.h"

namespace salsa::harness {

struct MetricStats {
  stats::Summary summary;
  int nan = 0;
  stats::Interval mean_ci, median_ci;
};

struct AneesGroup {
  std::string scenario;
  int runs = 0, steps = 0;  // steps: ticks used
  double anees_mean = 0.0;  // time average of ANEES_k
  double steps_in_bounds_frac = 0.0;
  stats::Interval bounds;     // AneesBounds(3, runs)
  std::vector<double> anees;  // ANEES_k per tick
  bool within() const { return bounds.Contains(anees_mean); }
};

struct GateResult {
  std::string name;          // SweepGate::Name()
  double value = 0.0;        // NaN when there was nothing to compute it on
  stats::Interval interval;  // the statistic's 95 % interval where one exists
  std::string bound;         // "<= 0.05", ">= 0.9", "within chi2 95 %"
  bool passed = false;
  std::string detail;  // e.g. per-scenario ANEES
};

struct VariantSummary {
  std::string name;
  int planned = 0, completed = 0, passed = 0, failed = 0, not_run = 0;
  std::vector<std::string> failed_trials;  // "<id> (<scenario> seed N, exit E)"
  stats::Interval pass_rate_ci;
  double pass_rate = 0.0;
  std::map<std::string, MetricStats> metrics;  // by name
  std::vector<AneesGroup> anees;               // by scenario, in plan order
  std::vector<GateResult> gates;
};

std::vector<VariantSummary> SummariseSweep(const SweepPlan& plan,
                                           const std::vector<TrialResult>& results);

nlohmann::ordered_json SummaryJson(const SweepPlan& plan,
                                   const std::vector<VariantSummary>& variants);

}  // namespace salsa::harness
