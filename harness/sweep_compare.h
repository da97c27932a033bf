// `salsa sweep compare BASE_DIR NEW_DIR`: did a change make the SLAM better or
// worse? Trials are paired by (scenario, seed, variant) — the same trial in
// both sweeps — and per metric the paired differences new − base are judged
// (stats/paired.h): the median difference with its 95 % bootstrap interval,
// the Wilcoxon signed-rank p-value, and a verdict. A pair where either side is
// NaN or did not complete is left out (and counted).
// Metrics: those named, else the base plan's gated metrics, else
// final_position_error_m, final_heading_error_deg, ate_rmse_m, landmark_rmse_m,
// detection_precision, detection_recall. Which way is better comes from
// MetricHigherIsBetter (metric_names.h).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/stats/paired.h"

namespace salsa::harness {

struct MetricComparison {
  std::string metric;
  bool higher_is_better = false;
  double tolerance = 0.0;
  int unpaired = 0;  // pairs dropped (NaN or a trial that did not complete)
  double base_median = 0.0, new_median = 0.0;
  stats::PairedComparison paired;
  stats::Verdict verdict = stats::Verdict::kNoDetectableChange;
};

struct CompareOptions {
  std::vector<std::string> metrics;          // empty: the defaults above
  std::map<std::string, double> tolerances;  // metric -> tolerance in its unit (default 0)
  std::filesystem::path out_dir;             // compare.json / compare.md; empty: NEW_DIR
};

struct CompareResult {
  int pairs = 0;  // trials present in both plans
  std::vector<MetricComparison> metrics;
  int exit_code = 0;  // kExitThresholdMissed when a metric is worse
};

CompareResult CompareSweeps(const std::filesystem::path& base_dir,
                            const std::filesystem::path& new_dir, const CompareOptions& options);

// compare.md: a table for a pull-request comment.
std::string FormatCompareMarkdown(const std::string& base, const std::string& candidate,
                                  const CompareResult& r);

}  // namespace salsa::harness
