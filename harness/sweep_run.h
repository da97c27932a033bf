// Running the trials of a plan. Each trial is one `salsa run` child process
// (this executable, `run SCENARIO --out STAGING --set ...`), so a crash or a
// bad input in one trial is counted and named, never taken for a result.
//
// A trial's outputs go to DIR/trials/.partial-<id>-<host>-<pid>/ and, once the child
// has exited, are pruned (unless keep_all) to report.json, nees_pose.csv and
// log.txt (the child's output), trial.json is written (the trial, its exit
// code and status, its wall time) and the folder is renamed to
// DIR/trials/<id>/: a trial folder exists only complete. A trial whose folder
// holds trial.json and report.json is skipped, so a rerun resumes and an
// engine's retry is safe. A trial that failed (no report) is run again.
// Before a trial starts, its scenario file must hash as planned (InputError
// otherwise: a changed scenario needs a new plan).
//
// Threads: the parent only waits; up to `jobs` children run at once, each
// with CI=1 (no child progress lines) and `run --threads T` (TrialThreads): with
// T = 1 a trial simulates, processes and rasterizes on one thread
// (LP_NUM_THREADS=0, OpenCV on one thread), so J trials keep J cores busy
// without contending; T = 2 lets one trial at a time use two cores. On Ctrl-C
// or SIGTERM the children are interrupted, their staging folders removed,
// finished trials kept, and InterruptedError thrown.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/sweep_plan.h"

namespace salsa::harness {

// What trial.json says of a trial's process.
enum class TrialStatus { kPassed, kMissed, kFailed };
// "passed" (exit 0), "missed" (exit 1: ran, missed a threshold of its own),
// "failed" (any other exit, or killed by a signal: no result).
const char* TrialStatusName(TrialStatus s);
TrialStatus StatusOfExit(int exit_code);

struct SweepRunOptions {
  int jobs = 1;                            // child processes at once, >= 1
  bool keep_all = false;                   // keep every output of each run, not only the report
  int trial_threads = 0;                   // threads per trial, 1 or 2; 0: 1 when jobs > 1, else 2
  std::filesystem::path salsa_executable;  // the `salsa` to run trials with; empty: this process's
  std::filesystem::path frontend_cache;    // each trial's `run --frontend-cache` (empty: none)
};

struct SweepRunResult {
  int selected = 0, skipped = 0, passed = 0, missed = 0, failed = 0;
  std::vector<std::string> failed_ids;  // "<id> (exit N)" per failed trial
};

// The threads each trial runs with: trial_threads, or its default.
int TrialThreads(const SweepRunOptions& options);

// The folder of trial `id` under a sweep folder.
std::filesystem::path TrialDir(const std::filesystem::path& sweep_dir, const std::string& id);
// True when the trial's folder is complete (trial.json and report.json).
bool TrialDone(const std::filesystem::path& sweep_dir, const std::string& id);

SweepRunResult RunTrials(const std::filesystem::path& sweep_dir, const SweepPlan& plan,
                         const std::vector<int>& indices, const SweepRunOptions& options);

}  // namespace salsa::harness
