// `salsa sweep`: plan, run, merge and compare sweeps of trials
// (sweep_spec.h, sweep_plan.h, sweep_run.h, sweep_merge.h, sweep_compare.h).
#include <fmt/format.h>

#include <cstdio>
#include <fstream>

#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/sweep_compare.h"
#include "harness/sweep_generated.h"
#include "harness/sweep_merge.h"
#include "harness/sweep_plan.h"
#include "harness/sweep_run.h"
#include "harness/sweep_spec.h"
#include "harness/trial_selection.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

// Writes the plan, refusing a folder that already holds another plan.
SweepPlan PlanInto(const fs::path& spec_file, const fs::path& dir) {
  SweepSpec spec = LoadSweepSpec(spec_file);
  AddGeneratedScenarios(&spec, dir);
  const SweepPlan plan = MakePlan(spec);
  std::error_code ec;
  if (fs::is_regular_file(dir / "plan.json", ec)) {
    const SweepPlan old = ReadPlan(dir);
    if (old.plan_hash != plan.plan_hash) {
      throw InputError(dir.string() + ": holds another sweep's plan (plan " + old.plan_hash +
                       ", this spec " + plan.plan_hash + "); use a new --out folder");
    }
  }
  WritePlan(dir, plan);
  return plan;
}

// `engine_env`: whether an engine's index variables choose the trials (sweep
// run) or not (the all-in-one local form, which runs every trial).
int Run(const fs::path& dir, const SweepPlan& plan, const SweepRunArgs& args, bool engine_env) {
  const EnvLookup no_env = [](const char*) -> std::optional<std::string> { return std::nullopt; };
  const TrialSelection sel = SelectTrials(static_cast<int>(plan.trials.size()), args.index,
                                          args.shard, engine_env ? EnvLookup(ProcessEnv) : no_env);
  if (args.jobs < 1) throw InputError(fmt::format("-j {}: must be at least 1", args.jobs));
  SweepRunOptions options;
  options.jobs = args.jobs;
  options.keep_all = args.keep_all;
  options.trial_threads = args.trial_threads;
  options.frontend_cache = args.frontend_cache;
  std::printf("sweep run: %zu of %zu trials selected (%s), -j %d, %d thread(s) per trial\n",
              sel.indices.size(), plan.trials.size(), sel.source.c_str(), args.jobs,
              TrialThreads(options));
  std::fflush(stdout);
  const SweepRunResult r = RunTrials(dir, plan, sel.indices, options);
  if (!sel.status_file.empty()) std::ofstream(sel.status_file).flush();
  std::printf(
      "sweep run: %d run (%d passed, %d missed their thresholds, %d failed), %d skipped (done "
      "before)\n",
      r.passed + r.missed + r.failed, r.passed, r.missed, r.failed, r.skipped);
  for (const auto& f : r.failed_ids) std::printf("  failed: %s (see its log.txt)\n", f.c_str());
  return r.failed > 0 ? kExitThresholdMissed : kExitPassed;
}

}  // namespace

int RunSweepPlan(const fs::path& spec, const fs::path& out_dir) {
  const fs::path dir =
      out_dir.empty() ? fs::path("runs") / (spec.stem().string() + "-sweep") : out_dir;
  const SweepPlan plan = PlanInto(spec, dir);
  std::printf("sweep plan: %zu trials in %zu variant(s), plan %s; wrote %s\n", plan.trials.size(),
              plan.variants.size(), plan.plan_hash.c_str(), (dir / "plan.json").c_str());
  return kExitPassed;
}

int RunSweepRun(const SweepRunArgs& args) {
  return Run(args.dir, ReadPlan(args.dir), args, true);
}

int RunSweepMerge(const fs::path& dir) {
  return MergeSweep(dir).exit_code;
}

int RunSweepAll(const SweepRunArgs& args, const fs::path& out_dir) {
  std::error_code ec;
  fs::path dir = args.dir;
  SweepPlan plan;
  if (fs::is_directory(args.dir, ec)) {
    if (!out_dir.empty() && out_dir != args.dir)
      throw InputError("--out: a planned folder is its own output");
    plan = ReadPlan(args.dir);
  } else {
    dir = out_dir.empty() ? fs::path("runs") / (args.dir.stem().string() + "-sweep") : out_dir;
    plan = PlanInto(args.dir, dir);
    std::printf("sweep plan: %zu trials, plan %s; wrote %s\n", plan.trials.size(),
                plan.plan_hash.c_str(), (dir / "plan.json").c_str());
  }
  Run(dir, plan, args, false);
  return MergeSweep(dir).exit_code;
}

int RunSweepCompare(const SweepCompareArgs& args) {
  CompareOptions o;
  o.metrics = args.metrics;
  o.out_dir = args.out_dir;
  for (const auto& t : args.tolerances) {
    const auto eq = t.find('=');
    double v = 0;
    std::size_t used = 0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument(t);
      v = std::stod(t.substr(eq + 1), &used);
      if (used != t.size() - eq - 1 || !std::isfinite(v) || v < 0) throw std::invalid_argument(t);
    } catch (const std::exception&) {
      throw InputError("--tolerance " + t +
                       ": expected METRIC=x with x >= 0, e.g. ate_rmse_m=0.005");
    }
    o.tolerances[t.substr(0, eq)] = v;
  }
  return CompareSweeps(args.base, args.candidate, o).exit_code;
}

}  // namespace salsa::harness
