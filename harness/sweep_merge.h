// `salsa sweep merge DIR`: the trials' results gathered into one place.
//   trials.csv    one row per planned trial: id, index, variant, scenario,
//                 seed, exit_code, status (passed / missed / failed / not_run),
//                 then every metric of report.json (empty when not run);
//                 deterministic bytes
//   timing.csv    per trial with a report: wall_s, simulated_s, real_time_factor
//                 (the only numbers that differ between two runs of a sweep)
//   summary.json  per variant: trials, pass rate with its Wilson interval,
//                 every metric's statistics with bootstrap intervals, the
//                 Monte-Carlo ANEES per scenario, and each gate's result
//                 (sweep_summary.h); deterministic bytes
//   anees/<variant index>_<scenario>.csv   ANEES per tick with its bounds
//   figures/      box plots of each gated metric per variant, ANEES against
//                 time with its bounds, the metric against a numeric grid
//                 parameter, accuracy against real-time factor (sweep_figures.h)
//   index.html    one self-contained page: tables, figures, a link per trial
//   junit.xml     one testcase per gate per variant (value and interval as
//                 properties) and one per variant named `trials` that fails
//                 when a trial failed or did not run, naming them
// Returns kExitPassed when every gate holds and every trial completed,
// kExitThresholdMissed otherwise. A folder without a valid plan is an InputError.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/sweep_summary.h"

namespace salsa::harness {

struct MergeResult {
  int exit_code = 0;
  std::vector<VariantSummary> variants;
};

// `print`: the per-variant summary and gates on stdout.
MergeResult MergeSweep(const std::filesystem::path& sweep_dir, bool print = true);

// The files' contents (exposed for tests).
std::string FormatTrialsCsv(const SweepPlan& plan, const std::vector<TrialResult>& results);
std::string FormatSweepJunit(const std::vector<VariantSummary>& variants);
std::string FormatTimingCsv(const std::vector<TrialResult>& results);

}  // namespace salsa::harness
