#include "harness/sweep_plan.h"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <sstream>

#include "harness/errors.h"
#include "harness/io/content_hash.h"
#include "harness/output_dir.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

constexpr const char* kPlanFormat = "salsa-sweep-plan-1";

// The named variants (or "default"), each crossed with the grid's values.
std::vector<SweepVariant> Variants(const std::vector<NamedVariant>& named,
                                   const std::vector<SweepAxis>& grid) {
  std::vector<SweepVariant> out;
  for (const auto& n : named) out.push_back({n.name, n.set});
  if (grid.empty()) {
    if (out.empty()) out = {{"default", {}}};
    return out;
  }
  if (out.empty()) out = {{"", {}}};
  for (const auto& axis : grid) {
    std::vector<SweepVariant> next;
    for (const auto& v : out) {
      for (const auto& value : axis.values) {
        SweepVariant w = v;
        w.name += (w.name.empty() ? "" : ",") + axis.dotted_key + "=" + value;
        w.overrides.push_back({axis.dotted_key, value});
        next.push_back(std::move(w));
      }
    }
    out = std::move(next);
  }
  return out;
}

ordered_json OverridesJson(const std::vector<Override>& o) {
  ordered_json a = ordered_json::array();
  for (const auto& x : o) a.push_back(x.dotted_key + "=" + x.value);
  return a;
}

std::vector<Override> OverridesFrom(const json& a) {
  std::vector<Override> out;
  for (const auto& s : a) out.push_back(ParseOverride(s.get<std::string>()));
  return out;
}

ordered_json GateJson(const SweepGate& g) {
  ordered_json j = {{"metric", g.metric}, {"statistic", g.statistic}};
  if (g.min) j["min"] = *g.min;
  if (g.max) j["max"] = *g.max;
  return j;
}

SweepGate GateFrom(const json& j) {
  SweepGate g{j.at("metric").get<std::string>(), j.at("statistic").get<std::string>(), {}, {}};
  if (j.contains("min")) g.min = j.at("min").get<double>();
  if (j.contains("max")) g.max = j.at("max").get<double>();
  return g;
}

}  // namespace

std::string TrialId(const std::string& scenario_hash, const std::string& scenario_name,
                    std::uint64_t seed, const std::vector<Override>& overrides) {
  std::string content = scenario_hash + "\n" + scenario_name + "\n" + std::to_string(seed) + "\n";
  for (const auto& o : overrides) content += o.dotted_key + "=" + o.value + "\n";
  return ContentHash(content);
}

SweepPlan MakePlan(const SweepSpec& spec) {
  SweepPlan plan;
  plan.spec_file = spec.file;
  plan.variants = Variants(spec.variants, spec.grid);
  plan.gates = spec.gates;
  std::vector<std::string> hashes;
  for (const auto& sc : spec.scenarios) {
    try {
      hashes.push_back(FileContentHash(sc));
    } catch (const std::runtime_error& e) {
      throw InputError(spec.file.string() + ": " + e.what());
    }
  }
  std::string ids;
  for (std::size_t v = 0; v < plan.variants.size(); ++v) {
    for (std::size_t s = 0; s < spec.scenarios.size(); ++s) {
      for (const std::uint64_t seed : spec.seeds) {
        SweepTrial t;
        t.index = static_cast<int>(plan.trials.size());
        t.variant = static_cast<int>(v);
        t.scenario = spec.scenarios[s];
        t.scenario_name = s < spec.scenario_names.size() ? spec.scenario_names[s]
                                                         : spec.scenarios[s].stem().string();
        t.scenario_hash = hashes[s];
        t.seed = seed;
        t.overrides = spec.set;
        t.overrides.insert(t.overrides.end(), plan.variants[v].overrides.begin(),
                           plan.variants[v].overrides.end());
        t.overrides.push_back({"seed", std::to_string(seed)});
        t.id = TrialId(t.scenario_hash, t.scenario_name, seed, t.overrides);
        ids += t.id;
        plan.trials.push_back(std::move(t));
      }
    }
  }
  plan.plan_hash = ContentHash(ids);
  return plan;
}

std::string FormatPlanJson(const SweepPlan& plan) {
  ordered_json variants = ordered_json::array();
  for (const auto& v : plan.variants)
    variants.push_back({{"name", v.name}, {"overrides", OverridesJson(v.overrides)}});
  ordered_json gates = ordered_json::array();
  for (const auto& g : plan.gates) gates.push_back(GateJson(g));
  const ordered_json head = {{"format", kPlanFormat},       {"spec", plan.spec_file.string()},
                             {"plan_hash", plan.plan_hash}, {"trial_count", plan.trials.size()},
                             {"variants", variants},        {"gates", gates}};
  std::string out = head.dump(2);
  out.pop_back();  // the closing brace: the trials follow, one per line
  out += ",\n  \"trials\": [";
  // Written by hand, a trial per line: 100 000 trials in well under a second.
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    const SweepTrial& t = plan.trials[i];
    out += i ? ",\n    " : "\n    ";
    out += "{\"index\": " + std::to_string(t.index) + ", \"id\": \"" + t.id +
           "\", \"variant\": " + std::to_string(t.variant) +
           ", \"scenario\": " + json(t.scenario.string()).dump() +
           ", \"scenario_name\": " + json(t.scenario_name).dump() + ", \"scenario_hash\": \"" +
           t.scenario_hash + "\", \"seed\": " + std::to_string(t.seed) + ", \"overrides\": [";
    for (std::size_t k = 0; k < t.overrides.size(); ++k) {
      out += (k ? ", " : "") + json(t.overrides[k].dotted_key + "=" + t.overrides[k].value).dump();
    }
    out += "]}";
  }
  out += plan.trials.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

SweepPlan PlanFromJson(const json& j, const std::string& where) {
  try {
    if (j.at("format").get<std::string>() != kPlanFormat) {
      throw InputError(where + ": format '" + j.at("format").get<std::string>() + "', expected " +
                       kPlanFormat);
    }
    SweepPlan plan;
    plan.spec_file = j.at("spec").get<std::string>();
    plan.plan_hash = j.at("plan_hash").get<std::string>();
    for (const auto& v : j.at("variants")) {
      plan.variants.push_back({v.at("name").get<std::string>(), OverridesFrom(v.at("overrides"))});
    }
    for (const auto& g : j.at("gates")) plan.gates.push_back(GateFrom(g));
    std::string ids;
    for (const auto& tj : j.at("trials")) {
      SweepTrial t;
      t.index = tj.at("index").get<int>();
      t.id = tj.at("id").get<std::string>();
      t.variant = tj.at("variant").get<int>();
      t.scenario = tj.at("scenario").get<std::string>();
      t.scenario_name = tj.at("scenario_name").get<std::string>();
      t.scenario_hash = tj.at("scenario_hash").get<std::string>();
      t.seed = tj.at("seed").get<std::uint64_t>();
      t.overrides = OverridesFrom(tj.at("overrides"));
      if (t.index != static_cast<int>(plan.trials.size()) || t.variant < 0 ||
          t.variant >= static_cast<int>(plan.variants.size()) ||
          t.id != TrialId(t.scenario_hash, t.scenario_name, t.seed, t.overrides)) {
        throw InputError(
            fmt::format("{}: trial {} is not consistent (edited by hand?)", where, t.index));
      }
      ids += t.id;
      plan.trials.push_back(std::move(t));
    }
    if (ContentHash(ids) != plan.plan_hash)
      throw InputError(where + ": plan_hash does not match its trials");
    return plan;
  } catch (const json::exception& e) {
    throw InputError(where + ": not a sweep plan (" + std::string(e.what()) + ")");
  }
}

void WritePlan(const fs::path& dir, const SweepPlan& plan) {
  const OutputDir out(dir);
  out.WriteText("plan.json", FormatPlanJson(plan));
}

SweepPlan ReadPlan(const fs::path& dir) {
  const fs::path file = dir / "plan.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw InputError(
        dir.string() +
        ": not a sweep folder (no plan.json; `salsa sweep plan SPEC --out DIR` makes one)");
  }
  std::ifstream in(file, std::ios::binary);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  return PlanFromJson(j, file.string());
}

}  // namespace salsa::harness
