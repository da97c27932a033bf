// The `salsa` command line: parses arguments, dispatches to a command, and maps
// errors to exit codes (DESIGN.md): 0 passed, 1 a threshold missed, 2 bad input
// or usage, 3 the environment failed, 128 + the signal's number interrupted
// (130 SIGINT, 143 SIGTERM, 129 SIGHUP), 4 an internal error.
#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/metrics/metric_names.h"
#include "harness/version.h"

namespace h = salsa::harness;

namespace {

std::vector<h::Override> ParseSets(const std::vector<std::string>& sets) {
  std::vector<h::Override> out;
  for (const auto& s : sets) out.push_back(h::ParseOverride(s));
  return out;
}

// Error messages are one line: MuJoCo's own span several.
std::string OneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (std::size_t i; (i = s.find('\n')) != std::string::npos;) s.replace(i, 1, "; ");
  return s;
}

std::string MetricList() {
  std::size_t width = 0;
  for (const auto& m : h::KnownMetrics()) width = std::max(width, m.name.size());
  for (const auto& m : h::TimingMetrics()) width = std::max(width, m.name.size());
  const auto line = [&](const h::MetricInfo& m) {
    return "\n  " + m.name + std::string(width + 2 - m.name.size(), ' ') + m.meaning;
  };
  std::string s =
      "Metrics of report.json, for thresholds (nan, written null, when undefined for the run):";
  for (const auto& m : h::KnownMetrics()) s += line(m);
  s += "\nTiming of report.json a threshold may also name (`real_time_factor` alone is read as "
       "`timing.real_time_factor`):";
  for (const auto& m : h::TimingMetrics()) s += line(m);
  return s;
}

// CLI11's usage errors as one line in salsa's style: "salsa: <what>; see ...".
int UsageError(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::string what = OneLine(e.what());
  std::string command;
  for (const CLI::App* sub : app.get_subcommands()) command = sub->get_name();
  if (command.empty() && argc > 1 && argv[1][0] != '-') {
    what =
        std::string("unknown command '") + argv[1] +
        "' (commands: run, record, replay, render, detect, detect-eval, sweep, ablate, generate)";
  }
  const std::string help = command.empty() ? "salsa --help" : "salsa " + command + " --help";
  std::fprintf(stderr, "salsa: %s; see '%s'\n", what.c_str(), help.c_str());
  return h::kExitBadInput;
}

// Every --out: an empty folder name is a usage error, not the current folder.
const CLI::Validator kNonEmptyOut(
    [](const std::string& s) {
      return s.empty() ? std::string("must not be empty") : std::string();
    },
    "");

void AddCommon(CLI::App* cmd, h::CommonArgs* a, std::vector<std::string>* sets, const char* what) {
  cmd->add_option("SCENARIO", a->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", a->out_dir,
                  std::string("output folder (default runs/<scenario>-") + what + ")")
      ->check(kNonEmptyOut);
  cmd->add_option("--set", *sets,
                  "override a scenario key, dotted path, repeatable: --set camera.width_px=320")
      ->type_name("KEY=VALUE");
}

}  // namespace

namespace {

// glibc returns the top of the main heap to the kernel whenever more than
// M_TRIM_THRESHOLD of it is free, and its dynamic mmap threshold serves the
// detector's per-frame maps (1-3 MB each at 640x480) with fresh mappings, so
// on the main thread every frame faulted its working memory in again: a
// one-thread run of the living-room loop took 15.4 s of CPU, 5.4 s of it in
// the kernel, with 0.9 million page faults; with these limits 5.1 s and 39 000.
// Blocks above 64 MB (none in a run) are still mapped and unmapped alone.
void KeepHeapMemory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  KeepHeapMemory();
  CLI::App app{
      "salsa: a simulation-in-the-loop test harness for salient-landmark visual SLAM.\n"
      "Exit codes: 0 ran and met every threshold, 1 ran and missed one, 2 bad input or\n"
      "usage, 3 the environment failed (no EGL display, a full disk, say), 4 an internal error;\n"
      "interrupted by SIGINT (Ctrl-C), SIGTERM or SIGHUP: 128 + the signal's number (130, 143, "
      "129)."};
  app.set_version_flag("--version", std::string("salsa ") + h::Version());
  app.require_subcommand(1);
  app.fallthrough(false);

  h::CommonArgs run_args, record_args, eval_args;
  std::vector<std::string> run_sets, record_sets, eval_sets, render_sets, detect_sets;
  h::RenderArgs render_args;
  h::DetectArgs detect_args;

  CLI::App* run = app.add_subcommand(
      "run",
      "run a scenario end to end and score it; writes report.json, junit.xml, trajectories (TUM),\n"
      "measurement CSVs, occupancy maps and figures");
  AddCommon(run, &run_args, &run_sets, "run");
  run->add_option(
         "--threads", run_args.threads,
         "2 (default): the simulation renders ahead on its own thread; 1: one thread, same results")
      ->check(CLI::Range(1, 2));
  run->add_option("--frontend-cache", run_args.frontend_cache,
                  "reuse the front end's per-frame output kept in DIR for this scenario's images "
                  "and\ndetector and stereo options (a hit renders and detects nothing), or "
                  "build it there")
      ->type_name("DIR")
      ->check(kNonEmptyOut);
  std::string run_outputs = "all";
  run->add_option("--outputs", run_outputs,
                  "all (default): every output; report: report.json, junit.xml and nees_pose.csv "
                  "only\n(a sweep's trials keep no more unless --keep all)")
      ->check(CLI::IsMember({"all", "report"}));
  run->footer(MetricList());

  CLI::App* record = app.add_subcommand(
      "record",
      "drive the scenario's path and write its sensor stream and truth as a dataset folder");
  AddCommon(record, &record_args, &record_sets, "record");

  h::CommonArgs replay_args;
  std::vector<std::string> replay_sets;
  std::string replay_outputs = "all";
  CLI::App* replay = app.add_subcommand(
      "replay",
      "run the core on a dataset written by `salsa record` (no simulator, no EGL) and score it\n"
      "against the dataset's truth: the same outputs and numbers as `salsa run`");
  replay->add_option("DATASET", replay_args.scenario, "dataset folder (salsa record --out)")
      ->required();
  replay->add_option("--out", replay_args.out_dir, "output folder (default runs/<scenario>-replay)")
      ->check(kNonEmptyOut);
  replay
      ->add_option("--set", replay_sets,
                   "override a key the recording does not fix, repeatable: detector.*, stereo.*,\n"
                   "slam.*, oracle.*, grid.* but grid.cell_m, thresholds, description")
      ->type_name("KEY=VALUE");
  replay
      ->add_option("--threads", replay_args.threads,
                   "2 (default): frames are decoded ahead on their own thread; 1: one thread, "
                   "same results")
      ->check(CLI::Range(1, 2));
  replay
      ->add_option("--outputs", replay_outputs,
                   "all (default): every output; report: report.json, junit.xml and nees_pose.csv "
                   "only")
      ->check(CLI::IsMember({"all", "report"}));
  replay->footer(
      "Exit codes as `salsa run`: 0 every threshold met, 1 one missed, 2 a missing, truncated or\n"
      "corrupted dataset (or a --set the recording fixes), 3 the environment failed.");

  CLI::App* render = app.add_subcommand(
      "render", "render one stereo frame, laser scan and the truth grid at a pose");
  AddCommon(render, &render_args.common, &render_sets, "render");
  render->add_option("--at", render_args.at, "robot pose x_m,y_m,heading_deg")->required();

  CLI::App* detect = app.add_subcommand(
      "detect",
      "run the salient-feature detector on one image and write every stage (paper Fig. 2-16)");
  detect->add_option("IMAGE", detect_args.image, "image file (PNG, JPEG, ...)")->required();
  detect->add_option("--out", detect_args.out_dir, "output folder (default runs/<image>-detect)")
      ->check(kNonEmptyOut);
  detect->add_option("--scenario", detect_args.scenario,
                     "take the detector settings from this scenario");
  detect
      ->add_option("--set", detect_sets,
                   "override a scenario key (with --scenario): detector.ring_px=12")
      ->type_name("KEY=VALUE");

  CLI::App* eval = app.add_subcommand(
      "detect-eval",
      "score the detector on the scenario's camera frames against the truth masks, with baselines");
  AddCommon(eval, &eval_args, &eval_sets, "detect-eval");

  // salsa sweep: SPEC --out DIR or DIR (all in one), or plan / run / merge / compare.
  CLI::App* sweep = app.add_subcommand(
      "sweep", "trials over seeds x scenarios x options, statistics and gates, A/B comparison");
  sweep->require_subcommand(0, 1);
  h::SweepRunArgs sweep_all;
  std::string sweep_all_out, sweep_keep = "report";
  auto add_run_opts = [&](CLI::App* c, h::SweepRunArgs* a, std::string* keep) {
    c->add_option("--index", a->index, "run only trial I (0-based)");
    c->add_option("--shard", a->shard, "run trials i with i mod N == K (K/N, 0-based)");
    c->add_option("-j,--jobs", a->jobs, "trial processes at once (default 1)");
    c->add_option(
         "--trial-threads", a->trial_threads,
         "threads per trial, 1 or 2 (default: 1 with -j above 1, else 2); results do not change")
        ->check(CLI::Range(1, 2));
    c->add_option(
         "--frontend-cache", a->frontend_cache,
         "each trial reuses (or builds) the front-end cache entries in DIR: trials that "
         "differ\nonly in noise seeds, odometry, laser noise, slam, grid or oracle keys share "
         "one")
        ->type_name("DIR")
        ->check(kNonEmptyOut);
    c->add_option("--keep", *keep,
                  "report (default: report.json, nees_pose.csv, log.txt) or all (every output)")
        ->check(CLI::IsMember({"report", "all"}));
  };
  sweep->add_option("SPEC_OR_DIR", sweep_all.dir,
                    "a sweep spec (plan, run, merge) or a planned folder (run, merge)");
  sweep
      ->add_option("--out", sweep_all_out,
                   "the sweep folder for a spec (default runs/<spec>-sweep)")
      ->check(kNonEmptyOut);
  add_run_opts(sweep, &sweep_all, &sweep_keep);
  sweep->footer(
      "Without --index/--shard a run takes its trials from SALSA_TRIAL_INDEX, "
      "SLURM_ARRAY_TASK_ID,\n"
      "JOB_COMPLETION_INDEX, AWS_BATCH_JOB_ARRAY_INDEX, CI_NODE_INDEX/CI_NODE_TOTAL or\n"
      "GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS, in that order; else it runs them all.\n"
      "Exit codes: merge 0 every gate holds, 1 a gate missed or a trial failed; run 0 every trial\n"
      "completed, 1 a trial failed; compare 1 when a metric is worse beyond its tolerance (p < "
      "0.05).");
  std::string plan_spec, plan_out;
  CLI::App* sweep_plan = sweep->add_subcommand(
      "plan", "write DIR/plan.json: every trial, in a fixed order, with a stable id");
  sweep_plan->add_option("SPEC", plan_spec, "sweep spec (YAML)")->required();
  sweep_plan->add_option("--out", plan_out, "the sweep folder (default runs/<spec>-sweep)")
      ->check(kNonEmptyOut);
  h::SweepRunArgs run_sweep;
  std::string run_keep = "report";
  CLI::App* sweep_run =
      sweep->add_subcommand("run", "run the plan's trials (all, one, or a shard); resumes");
  sweep_run->add_option("DIR", run_sweep.dir, "a planned sweep folder")->required();
  add_run_opts(sweep_run, &run_sweep, &run_keep);
  std::string merge_dir;
  CLI::App* sweep_merge = sweep->add_subcommand(
      "merge", "trials.csv, summary.json (statistics with intervals), junit.xml (the gates)");
  sweep_merge->add_option("DIR", merge_dir, "a sweep folder")->required();
  h::SweepCompareArgs cmp;
  CLI::App* sweep_compare = sweep->add_subcommand(
      "compare",
      "pair two sweeps' trials: median difference, Wilcoxon p, better / worse / no change");
  sweep_compare->add_option("BASE_DIR", cmp.base, "the baseline sweep folder")->required();
  sweep_compare->add_option("NEW_DIR", cmp.candidate, "the new sweep folder")->required();
  sweep_compare->add_option(
      "--metric", cmp.metrics,
      "a metric to compare (repeatable); timing.real_time_factor compares the speed");
  sweep_compare->add_option("--tolerance", cmp.tolerances,
                            "METRIC=x: a change within x is no change (repeatable)");
  sweep_compare
      ->add_option("--out", cmp.out_dir, "where compare.json and compare.md go (default NEW_DIR)")
      ->check(kNonEmptyOut);

  h::GenerateArgs gen_args;
  std::vector<std::string> gen_sets;
  CLI::App* generate = app.add_subcommand("generate",
                                          "write a procedural apartment: scene.xml, assets/, "
                                          "loop.yaml, loop_reverse.yaml, generate.json");
  generate
      ->add_option("--seed", gen_args.seed,
                   "the apartment's seed (train set 0-999, test set 1000-1049)")
      ->required()
      ->check(CLI::NonNegativeNumber);
  generate
      ->add_option("--out", gen_args.out_dir,
                   "the folder to write (replaced whole when it holds an apartment)")
      ->required()
      ->check(kNonEmptyOut);
  generate->add_option("--rooms", gen_args.rooms, "rooms, 2-6 (default 3)");
  generate->add_option("--size-m", gen_args.size_m,
                       "outer size WxH in metres, each 6-20 (default: drawn from 8-14)");
  generate->add_option("--image-root", gen_args.image_root,
                       "where Debian's image packages are installed (default /usr/share)");
  generate->add_option("--set", gen_sets, "a generator option, repeatable: --set posters_max=10")
      ->type_name("KEY=VALUE");
  generate->footer(h::GenerateOptionsHelp());

  h::AblateArgs ablate_args;
  std::vector<std::string> ablate_sets;
  CLI::App* ablate = app.add_subcommand("ablate",
                                        "the ablation ladder of a scenario (filter oracles, "
                                        "detector variants) over seeds: one table");
  ablate->add_option("SCENARIO", ablate_args.scenario, "scenario file (YAML)")->required();
  ablate->add_option("--seeds", ablate_args.seeds,
                     "noise seeds: a-b, [1, 5, 9] or one (default 1-5)");
  ablate
      ->add_option("--out", ablate_args.out_dir, "output folder (default runs/<scenario>-ablation)")
      ->check(kNonEmptyOut);
  ablate->add_option("-j,--jobs", ablate_args.jobs, "trial processes at once (default 1)");
  ablate
      ->add_option("--frontend-cache", ablate_args.frontend_cache,
                   "every trial reuses (or builds) front-end cache entries in DIR: the filter "
                   "rungs share\ntheir images and features over every seed")
      ->type_name("DIR")
      ->check(kNonEmptyOut);
  ablate
      ->add_option("--set", ablate_sets,
                   "override a scenario key for every rung, repeatable: --set camera.width_px=320")
      ->type_name("KEY=VALUE");
  ablate->footer(
      "Rungs: real, known_association, perfect_odometry, both_oracles, paper_detector,\n"
      "all_candidates, uniformity_only, entropy_only, spectral_residual, fine_grained.\n"
      "Writes ablation.md, ablation.json, ablation.png and the sweep's files (summary.json, ...).\n"
      "Exit codes: 0 every trial completed, 1 a trial failed (its thresholds do not count).");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return UsageError(app, e, argc, argv);
  }

  h::InstallInterruptHandler();
  try {
    if (*run) {
      run_args.overrides = ParseSets(run_sets);
      run_args.report_only = run_outputs == "report";
      return h::RunScenario(run_args);
    }
    if (*record) {
      record_args.overrides = ParseSets(record_sets);
      return h::RunRecord(record_args);
    }
    if (*replay) {
      replay_args.overrides = ParseSets(replay_sets);
      replay_args.report_only = replay_outputs == "report";
      return h::RunReplay(replay_args);
    }
    if (*render) {
      render_args.common.overrides = ParseSets(render_sets);
      return h::RunRender(render_args);
    }
    if (*detect) {
      detect_args.overrides = ParseSets(detect_sets);
      return h::RunDetect(detect_args);
    }
    if (*sweep) {
      if (*sweep_plan) return h::RunSweepPlan(plan_spec, plan_out);
      if (*sweep_run) {
        run_sweep.keep_all = run_keep == "all";
        return h::RunSweepRun(run_sweep);
      }
      if (*sweep_merge) return h::RunSweepMerge(merge_dir);
      if (*sweep_compare) return h::RunSweepCompare(cmp);
      if (sweep_all.dir.empty())
        throw h::InputError("sweep: give a spec or a sweep folder (see salsa sweep --help)");
      sweep_all.keep_all = sweep_keep == "all";
      return h::RunSweepAll(sweep_all, sweep_all_out);
    }
    if (*ablate) {
      ablate_args.overrides = ParseSets(ablate_sets);
      return h::RunAblate(ablate_args);
    }
    if (*generate) {
      gen_args.sets = ParseSets(gen_sets);
      return h::RunGenerate(gen_args);
    }
    if (*eval) {
      eval_args.overrides = ParseSets(eval_sets);
      return h::RunDetectEval(eval_args);
    }
  } catch (const h::InputError& e) {
    std::fprintf(stderr, "salsa: %s\n", OneLine(e.what()).c_str());
    return h::kExitBadInput;
  } catch (const h::EnvironmentError& e) {
    std::fprintf(stderr, "salsa: environment: %s\n", OneLine(e.what()).c_str());
    return h::kExitEnvironment;
  } catch (const h::InterruptedError&) {
    std::fprintf(
        stderr,
        "\nsalsa: interrupted; files already written are complete, nothing is half-written\n");
    return h::InterruptExitCode();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "salsa: internal error: %s\n", e.what());
    return h::kExitInternal;
  }
  return h::kExitBadInput;
}
