// The `salsa` subcommands. Each returns its exit code (errors.h) or throws
// InputError / EnvironmentError, caught once in main.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/overrides.h"

namespace salsa::harness {

struct CommonArgs {
  std::filesystem::path scenario;        // the scenario file
  std::filesystem::path out_dir;         // where outputs go (created; reused if it exists)
  std::vector<Override> overrides;       // --set key=value, in order
  int threads = 2;                       // run --threads: 1 simulates and processes on one thread
  std::filesystem::path frontend_cache;  // run --frontend-cache DIR (empty: none)
  bool report_only = false;  // run --outputs report: report.json, junit.xml, nees_pose.csv only
};

struct RenderArgs {
  CommonArgs common;
  std::string at;  // "x,y,heading_deg"
};
int RunRender(const RenderArgs& args);

int RunRecord(const CommonArgs& args);

// `salsa replay DATASET`: args.scenario is the dataset folder (cmd_replay.cc).
int RunReplay(const CommonArgs& args);

struct DetectArgs {
  std::filesystem::path image;
  std::filesystem::path out_dir;
  std::filesystem::path scenario;  // optional: take the detector section from it
  std::vector<Override> overrides;
};
int RunDetect(const DetectArgs& args);

int RunDetectEval(const CommonArgs& args);

int RunScenario(const CommonArgs& args);

// `salsa sweep ...` (cmd_sweep.cc).
struct SweepRunArgs {
  std::filesystem::path dir;         // the sweep folder (or, for RunSweepAll, a spec or a folder)
  std::optional<int> index;          // --index I
  std::optional<std::string> shard;  // --shard K/N
  int jobs = 1;                      // -j J
  int trial_threads = 0;             // --trial-threads T (0: 1 with -j > 1, else 2)
  bool keep_all = false;             // --keep all
  std::filesystem::path frontend_cache;  // --frontend-cache DIR, passed to every trial
};
int RunSweepPlan(const std::filesystem::path& spec, const std::filesystem::path& out_dir);
int RunSweepRun(const SweepRunArgs& args);
int RunSweepMerge(const std::filesystem::path& dir);
// SPEC --out DIR (plan, run, merge) or a planned DIR (run, merge): the local
// form, so it runs every trial (or --index/--shard) whatever engine variables are set.
int RunSweepAll(const SweepRunArgs& args, const std::filesystem::path& out_dir);

struct AblateArgs {
  std::filesystem::path scenario;
  std::string seeds = "1-5";  // --seeds, as a sweep spec's seeds:
  std::filesystem::path out_dir;
  int jobs = 1;                          // -j J
  std::vector<Override> overrides;       // --set, for every rung
  std::filesystem::path frontend_cache;  // --frontend-cache DIR, for every trial
};
// `salsa ablate` (ablation.h): the ladder as a sweep into out_dir, then its table.
int RunAblate(const AblateArgs& args);

struct SweepCompareArgs {
  std::filesystem::path base, candidate, out_dir;
  std::vector<std::string> metrics;
  std::vector<std::string> tolerances;  // METRIC=x
};
int RunSweepCompare(const SweepCompareArgs& args);

// `salsa generate` (cmd_generate.cc).
struct GenerateArgs {
  std::uint64_t seed = 0;
  std::filesystem::path out_dir;
  int rooms = 3;
  std::string size_m;                // "WxH", empty: drawn
  std::filesystem::path image_root;  // empty: /usr/share
  std::vector<Override> sets;        // --set key=value
};
int RunGenerate(const GenerateArgs& args);
// The --set keys with defaults and meanings, for `salsa generate --help`.
std::string GenerateOptionsHelp();

}  // namespace salsa::harness
