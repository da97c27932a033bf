// The results of a sweep's trials, read back from DIR/trials/<id>/: each
// trial's exit status (trial.json), its metrics (report.json; null -> NaN) and
// its pose NEES per tick (nees_pose.csv). A trial with no folder has not run.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/sweep_plan.h"
#include "harness/sweep_run.h"

namespace salsa::harness {

struct TrialResult {
  const SweepTrial* trial = nullptr;
  bool ran = false;  // trial.json exists
  int exit_code = -1;
  TrialStatus status = TrialStatus::kFailed;
  bool has_report = false;                // report.json read
  bool passed = false;                    // report.json's own verdict (its thresholds)
  std::map<std::string, double> metrics;  // report.json metrics, NaN for null
  std::map<std::string, double>
      timing;                     // report.json timing scalars (wall_s, real_time_factor, ...)
  std::vector<double> nees_pose;  // per tick; empty when absent
  std::string log_tail;           // the child's last lines, for a failed trial
  std::string salsa_version;      // the build that ran it (trial.json); "" when not recorded
};

// One result per plan trial, in plan order. Throws InputError for a trial
// folder whose files are corrupt (naming the file).
std::vector<TrialResult> ReadTrialResults(const std::filesystem::path& sweep_dir,
                                          const SweepPlan& plan);

}  // namespace salsa::harness
