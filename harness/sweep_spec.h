// SweepSpec: a sweep spec file (YAML), validated like a scenario — which
// scenarios, which noise seeds, which option variants, and the statistical
// gates over the trials of each variant. Unknown keys, wrong types and bad
// values are InputErrors naming the file and the key.
//
//   scenarios: [../three_rooms/loop.yaml]     # relative to the spec file
//   seeds: 1-20                               # "a-b", a list [1, 5, 9], or one integer
//   grid: {slam.min_descriptor_matches: [6, 8, 10]}   # every combination is a variant
//   variants:                                 # named variants, each a set (crossed with the grid)
//     - {name: paper, set: {detector.preset: paper}}
//   set: {camera.width_px: 640}               # applied to every trial (before the variants)
//   gates:
//     pass_rate: {min: 0.9}                   # share of trials meeting their own thresholds
//     final_position_error_m: {median: {max: 0.05}, p90: {max: 0.10}}
//     anees_pose: {within_chi2_95: true}      # Monte-Carlo ANEES inside its 95 % chi-square bounds
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/overrides.h"

namespace salsa::harness {

// The statistics a metric gate may bound (stats::Summary's fields).
inline constexpr const char* kGateStatistics[] = {"mean", "median", "p10", "p90",
                                                  "min",  "max",    "sd"};

struct SweepGate {
  std::string metric;  // a report.json metric, "pass_rate" or "anees_pose"
  std::string
      statistic;  // one of kGateStatistics; "rate" for pass_rate; "within_chi2_95" for anees_pose
  std::optional<double> min, max;  // bounds (within_chi2_95 has neither)

  std::string Name()
      const;  // "final_position_error_m.median", "pass_rate", "anees_pose.within_chi2_95"
};

// One entry of `variants:`: a name for reports and the overrides it applies
// (after `set:`, before the grid's values).
struct NamedVariant {
  std::string name;           // [A-Za-z0-9_.-]+, unique in the spec
  std::vector<Override> set;  // may be empty (the spec's trials as they are)
};

struct SweepAxis {
  std::string dotted_key;           // a scenario key, as for --set
  std::vector<std::string> values;  // YAML text of each value, in the spec's order
};

// `generated:`: apartments that `salsa generate` makes when the sweep is
// planned (into <sweep>/apartments/<seed>/), each adding its scenarios.
struct SweepGenerated {
  std::string set;                   // "train" (0-999) or "test" (1000-1049)
  std::vector<std::uint64_t> seeds;  // apartment seeds, all inside the set (default: the whole set)
  std::vector<std::string> scenarios;  // "loop" and/or "loop_reverse" (default loop)
  int rooms = 3;                       // options: {rooms: K}
  std::vector<Override> options;       // options: any other `salsa generate --set` key
};

struct SweepSpec {
  std::filesystem::path file;
  std::vector<std::filesystem::path>
      scenarios;  // resolved against the spec's folder: absolute, normalised
  std::vector<std::string>
      scenario_names;  // per scenario: its file stem ("loop"), or "apartment_1000/loop"
  std::optional<SweepGenerated> generated;  // apartments to add at planning (AddGeneratedScenarios)
  std::vector<std::uint64_t> seeds;         // in the spec's order, no duplicates
  std::vector<NamedVariant> variants;       // in the spec's order (empty: none named)
  std::vector<SweepAxis> grid;              // in the spec's order; the last varies fastest
  std::vector<Override> set;                // in the spec's order
  std::vector<SweepGate> gates;             // in the spec's order
};

// The most named variants a spec may list.
inline constexpr std::size_t kMaxNamedVariants = 1000;
// Limits that keep a typo from planning a billion trials.
inline constexpr std::uint64_t kMaxSweepSeeds = 100000;
inline constexpr std::uint64_t kMaxSweepTrials = 1000000;

// Reads and validates a spec. Every scenario must exist and load (its `--set`
// and grid overrides applied, so a bad key fails here, not in trial 712).
// Throws InputError (one line: file, key, value).
SweepSpec LoadSweepSpec(const std::filesystem::path& file);

// Checks that `scenario` loads with the spec's `set:` and every grid value
// (InputError naming the spec and the override otherwise).
void ValidateSpecScenario(const SweepSpec& spec, const std::filesystem::path& scenario);

// The same from YAML text; `file` names it in messages and anchors relative paths.
SweepSpec ParseSweepSpec(const std::string& yaml_text, const std::filesystem::path& file);

// "3", "1-20", "[1, 5]" as YAML: the seeds of a `seeds:` value. Throws InputError
// with `where` in the message.
std::vector<std::uint64_t> ParseSeedRange(const std::string& text, const std::string& where);

}  // namespace salsa::harness
