// SweepPlan: every trial of a sweep in a fixed order, each a pure function of
// the plan and its index — the scenario file (with its content hash), the
// noise seed and the overrides — with a stable id, a hash of that content.
//
// Order: variants (the spec's named variants in order, each crossed with the
// grid's combinations, the last axis fastest), then scenarios in the spec's
// order, then seeds in the spec's order. A trial's overrides are the spec's
// `set`, then its named variant's set, then its grid values, then
// `seed=<seed>`: exactly the `--set` arguments its `salsa run` gets.
// plan.json (format "salsa-sweep-plan-1") is the contract between `sweep plan`
// and every `sweep run` shard on any machine.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/overrides.h"
#include "harness/sweep_spec.h"

namespace salsa::harness {

struct SweepVariant {
  // "default" without named variants or a grid; else the named variant's
  // name, then ",key=value" per grid axis ("paper,slam.x=1"; "key=value,..."
  // with a grid alone).
  std::string name;
  std::vector<Override> overrides;  // the named variant's set, then the grid values
};

struct SweepTrial {
  int index = 0;                   // position in the plan, 0-based
  std::string id;                  // ContentHash of (scenario hash, scenario name, seed, overrides)
  int variant = 0;                 // index into SweepPlan::variants
  std::filesystem::path scenario;  // as resolved from the spec
  std::string scenario_name;       // the file's stem
  std::string scenario_hash;       // FileContentHash of the scenario when planned
  std::uint64_t seed = 0;
  std::vector<Override> overrides;  // set, grid values, seed=<seed>
};

struct SweepPlan {
  std::filesystem::path spec_file;
  std::string plan_hash;  // ContentHash of every trial id in order
  std::vector<SweepVariant> variants;
  std::vector<SweepTrial> trials;
  std::vector<SweepGate> gates;
};

// Plans a validated spec. Reads each scenario file once to hash it.
SweepPlan MakePlan(const SweepSpec& spec);

// The trial id: ContentHash of its content (exposed for tests).
std::string TrialId(const std::string& scenario_hash, const std::string& scenario_name,
                    std::uint64_t seed, const std::vector<Override>& overrides);

// plan.json's text: a JSON object, one trial per line.
std::string FormatPlanJson(const SweepPlan& plan);
// Throws InputError naming `where` for a plan.json that is not one.
SweepPlan PlanFromJson(const nlohmann::json& json, const std::string& where);

// DIR/plan.json, written atomically; reading checks the format. Throws
// InputError (a missing or malformed plan) or EnvironmentError (cannot write).
void WritePlan(const std::filesystem::path& dir, const SweepPlan& plan);
SweepPlan ReadPlan(const std::filesystem::path& dir);

}  // namespace salsa::harness
