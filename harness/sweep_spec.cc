#include "harness/sweep_spec.h"

#include <cctype>
#include <unordered_set>

#include "harness/apartment_folder.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "harness/errors.h"
#include "harness/metrics/metric_names.h"
#include "harness/scenario.h"
#include "harness/yaml_checks.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

std::string Flow(const YAML::Node& node) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << node;
  return e.c_str();
}

class SpecReader {
 public:
  explicit SpecReader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(file_.string() + ": " + key + ": " + what);
  }

  std::uint64_t Seed(const std::string& text, const std::string& where) const {
    std::size_t used = 0;
    unsigned long long v = 0;
    try {
      if (text.empty() || text[0] == '-' || text[0] == '+') throw std::invalid_argument(text);
      v = std::stoull(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size()) {
      throw InputError(where + ": '" + text + "' is not a seed (a non-negative integer)");
    }
    return v;
  }

  const fs::path& file() const { return file_; }

 private:
  fs::path file_;
};

std::vector<fs::path> ReadScenarios(const YAML::Node& n, const SpecReader& r) {
  if (!n.IsDefined())
    r.Fail("scenarios", "is required (a list of scenario files, relative to the spec)");
  if (!n.IsSequence() || n.size() == 0)
    r.Fail("scenarios", "must be a non-empty list of scenario files");
  std::vector<fs::path> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar() || n[i].Scalar().empty()) {
      r.Fail(fmt::format("scenarios[{}]", i), "must be a file name");
    }
    // Absolute: plan.json is read by workers started anywhere (a Slurm task,
    // a pod), so its paths must not depend on where `sweep plan` ran.
    const fs::path p = fs::absolute(r.file().parent_path() / n[i].Scalar()).lexically_normal();
    if (std::find(out.begin(), out.end(), p) != out.end()) {
      r.Fail(fmt::format("scenarios[{}]", i), "'" + n[i].Scalar() + "' is listed twice");
    }
    out.push_back(p);
  }
  return out;
}

std::vector<SweepAxis> ReadGrid(const YAML::Node& n, const SpecReader& r) {
  std::vector<SweepAxis> out;
  if (!n.IsDefined()) return out;
  if (!n.IsMap()) r.Fail("grid", "must be a mapping of scenario keys to lists of values");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (!kv.second.IsSequence() || kv.second.size() == 0) {
      r.Fail("grid." + key, "must be a non-empty list of values");
    }
    SweepAxis axis{ParseOverride(key + "=0").dotted_key, {}};
    for (const auto& v : kv.second) axis.values.push_back(Flow(v));
    out.push_back(std::move(axis));
  }
  return out;
}

std::vector<Override> ReadSet(const YAML::Node& n, const SpecReader& r,
                              const std::string& where = "set") {
  std::vector<Override> out;
  if (!n.IsDefined()) return out;
  if (!n.IsMap()) r.Fail(where, "must be a mapping of scenario keys to values");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "seed") r.Fail(where + ".seed", "the seed is the sweep's `seeds:`, not a set value");
    out.push_back({ParseOverride(key + "=0").dotted_key, Flow(kv.second)});
  }
  return out;
}

std::vector<NamedVariant> ReadVariants(const YAML::Node& n, const SpecReader& r) {
  std::vector<NamedVariant> out;
  if (!n.IsDefined()) return out;
  if (!n.IsSequence() || n.size() == 0)
    r.Fail("variants", "must be a non-empty list of {name: ..., set: {key: value}}");
  if (n.size() > kMaxNamedVariants)
    r.Fail("variants", fmt::format("lists {} variants; at most {}", n.size(), kMaxNamedVariants));
  std::set<std::string> names;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string where = fmt::format("variants[{}]", i);
    const YAML::Node v = n[i];
    if (!v.IsMap()) r.Fail(where, "must be a mapping {name: ..., set: {key: value}}");
    for (const auto& kv : v) {
      if (!kv.first.IsScalar() || (kv.first.Scalar() != "name" && kv.first.Scalar() != "set"))
        r.Fail(where + "." + (kv.first.IsScalar() ? kv.first.Scalar() : "<key>"),
               "unknown key (name, set)");
    }
    if (!v["name"].IsDefined() || !v["name"].IsScalar() || v["name"].Scalar().empty())
      r.Fail(where + ".name", "is required (a name for reports)");
    NamedVariant nv;
    nv.name = v["name"].Scalar();
    for (char c : nv.name) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
        r.Fail(where + ".name", "'" + nv.name + "': letters, digits, '_', '-' and '.' only");
    }
    if (!names.insert(nv.name).second) r.Fail(where + ".name", "'" + nv.name + "' is listed twice");
    if (v["set"].IsDefined()) nv.set = ReadSet(v["set"], r, where + ".set");
    out.push_back(std::move(nv));
  }
  return out;
}

double Bound(const YAML::Node& n, const std::string& key, const SpecReader& r) {
  double v = 0;
  try {
    if (!n.IsScalar() || IsQuotedScalar(n)) throw YAML::Exception(YAML::Mark(), "");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    r.Fail(key, "must be a number");
  }
  if (!std::isfinite(v)) r.Fail(key, "must be a finite number");
  return v;
}

// {max: v} and/or {min: v}.
void ReadBounds(const YAML::Node& n, const std::string& key, SweepGate* g, const SpecReader& r) {
  if (!n.IsMap() || n.size() == 0) r.Fail(key, "must be {max: v} and/or {min: v}");
  for (const auto& kv : n) {
    const std::string b = kv.first.Scalar();
    if (b == "max") {
      g->max = Bound(kv.second, key + ".max", r);
    } else if (b == "min") {
      g->min = Bound(kv.second, key + ".min", r);
    } else {
      r.Fail(key + "." + b, "unknown bound (max or min)");
    }
  }
  if (g->min && g->max && *g->min > *g->max) r.Fail(key, "min is above max");
}

std::vector<SweepGate> ReadGates(const YAML::Node& n, const SpecReader& r) {
  std::vector<SweepGate> out;
  if (!n.IsDefined()) return out;
  if (!n.IsMap()) r.Fail("gates", "must be a mapping of metrics to statistics and bounds");
  for (const auto& kv : n) {
    const std::string metric = kv.first.Scalar();
    const std::string key = "gates." + metric;
    if (metric == "pass_rate") {
      SweepGate g{metric, "rate", {}, {}};
      ReadBounds(kv.second, key, &g, r);
      if ((g.min && (*g.min < 0 || *g.min > 1)) || (g.max && (*g.max < 0 || *g.max > 1))) {
        r.Fail(key, "a rate bound must be in [0, 1]");
      }
      out.push_back(g);
      continue;
    }
    if (metric == "anees_pose") {
      const YAML::Node w = kv.second.IsMap() ? kv.second["within_chi2_95"] : YAML::Node();
      if (!kv.second.IsMap() || kv.second.size() != 1 || !w.IsDefined() || !w.IsScalar() ||
          w.Scalar() != "true") {
        r.Fail(key, "must be {within_chi2_95: true}");
      }
      out.push_back({metric, "within_chi2_95", {}, {}});
      continue;
    }
    if (!IsKnownMetric(metric)) r.Fail(key, "unknown metric (see `salsa run --help`)");
    if (!kv.second.IsMap() || kv.second.size() == 0) {
      r.Fail(key, "must map statistics (mean, median, p10, p90, min, max, sd) to bounds");
    }
    for (const auto& s : kv.second) {
      const std::string stat = s.first.Scalar();
      const auto* end = std::end(kGateStatistics);
      if (std::find_if(std::begin(kGateStatistics), end,
                       [&](const char* k) { return stat == k; }) == end) {
        r.Fail(key + "." + stat, "unknown statistic (mean, median, p10, p90, min, max, sd)");
      }
      SweepGate g{metric, stat, {}, {}};
      ReadBounds(s.second, key + "." + stat, &g, r);
      out.push_back(g);
    }
  }
  return out;
}

SweepGenerated ReadGenerated(const YAML::Node& n, const SpecReader& r) {
  if (!n.IsMap())
    r.Fail("generated", "must be a mapping: {set: test, seeds: 1000-1009, scenario: loop}");
  SweepGenerated g;
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (k != "set" && k != "seeds" && k != "scenario" && k != "options") {
      r.Fail("generated." + k, "unknown key (set, seeds, scenario, options)");
    }
  }
  const YAML::Node set = n["set"];
  if (!set.IsDefined() || !set.IsScalar() || (set.Scalar() != "train" && set.Scalar() != "test")) {
    r.Fail("generated.set", "must be train (seeds 0-999) or test (seeds 1000-1049)");
  }
  g.set = set.Scalar();
  const std::uint64_t lo = g.set == "train" ? 0 : 1000, hi = g.set == "train" ? 999 : 1049;
  if (n["seeds"].IsDefined()) {
    g.seeds = ParseSeedRange(Flow(n["seeds"]), r.file().string() + ": generated.seeds");
    for (std::uint64_t s : g.seeds) {
      if (s < lo || s > hi) {
        r.Fail("generated.seeds",
               fmt::format("apartment {} is not in the {} set ({}-{})", s, g.set, lo, hi));
      }
    }
  } else {
    for (std::uint64_t s = lo; s <= hi; ++s) g.seeds.push_back(s);
  }
  const YAML::Node sc = n["scenario"];
  if (!sc.IsDefined()) {
    g.scenarios = {"loop"};
  } else {
    std::vector<std::string> names;
    if (sc.IsScalar())
      names.push_back(sc.Scalar());
    else if (sc.IsSequence())
      for (const auto& x : sc) names.push_back(x.IsScalar() ? x.Scalar() : "");
    if (names.empty()) r.Fail("generated.scenario", "must be loop, loop_reverse or a list of them");
    for (const auto& name : names) {
      if (name != "loop" && name != "loop_reverse")
        r.Fail("generated.scenario", "'" + name + "': must be loop or loop_reverse");
      if (std::find(g.scenarios.begin(), g.scenarios.end(), name) != g.scenarios.end()) {
        r.Fail("generated.scenario", "'" + name + "' is listed twice");
      }
      g.scenarios.push_back(name);
    }
  }
  const YAML::Node opts = n["options"];
  if (opts.IsDefined()) {
    if (!opts.IsMap())
      r.Fail("generated.options", "must be a mapping of `salsa generate` options to values");
    for (const auto& kv : opts) {
      const std::string k = kv.first.Scalar();
      if (!kv.second.IsScalar()) r.Fail("generated.options." + k, "must be a single value");
      if (k == "rooms") {
        try {
          g.rooms = kv.second.as<int>();
        } catch (const YAML::Exception&) {
          r.Fail("generated.options.rooms", "must be an integer");
        }
      } else {
        g.options.push_back({k, kv.second.Scalar()});
      }
    }
  }
  // The options are checked now, as `salsa generate` would check them.
  try {
    (void)MakeGenerateOptions(g.seeds.front(), g.rooms, "", {}, g.options);
  } catch (const InputError& e) {
    r.Fail("generated.options", e.what());
  }
  return g;
}

}  // namespace

std::string SweepGate::Name() const {
  if (statistic == "rate") return metric;
  return metric + "." + statistic;
}

std::vector<std::uint64_t> ParseSeedRange(const std::string& text, const std::string& where) {
  SpecReader r("");
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where + ": '" + text + "' is not a seed list (" + e.msg + ")");
  }
  std::vector<std::uint64_t> out;
  std::unordered_set<std::uint64_t> seen;  // a linear search made 1-100000 quadratic (fuzzing)
  auto add = [&](std::uint64_t s) {
    if (!seen.insert(s).second) {
      throw InputError(fmt::format("{}: seed {} is listed twice", where, s));
    }
    out.push_back(s);
    if (out.size() > kMaxSweepSeeds)
      throw InputError(fmt::format("{}: more than {} seeds", where, kMaxSweepSeeds));
  };
  auto add_item = [&](const std::string& item) {
    const auto dash = item.find('-', 1);
    if (dash == std::string::npos) {
      add(r.Seed(item, where));
      return;
    }
    const std::uint64_t a = r.Seed(item.substr(0, dash), where),
                        b = r.Seed(item.substr(dash + 1), where);
    if (b < a)
      throw InputError(where + ": '" + item +
                       "' is an empty range (the first seed is above the last)");
    if (b - a >= kMaxSweepSeeds)
      throw InputError(fmt::format("{}: more than {} seeds", where, kMaxSweepSeeds));
    for (std::uint64_t s = a; s <= b; ++s) add(s);
  };
  if (n.IsScalar()) {
    add_item(n.Scalar());
  } else if (n.IsSequence() && n.size() > 0) {
    for (const auto& item : n) {
      if (!item.IsScalar())
        throw InputError(where + ": a list of seeds holds integers or 'a-b' ranges");
      add_item(item.Scalar());
    }
  } else {
    throw InputError(where + ": must be a seed, a range 'a-b' or a list of them");
  }
  return out;
}

SweepSpec ParseSweepSpec(const std::string& yaml_text, const fs::path& file) {
  const SpecReader r(file);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(file.string() + ": not valid YAML: " + e.what());
  }
  CheckYamlKeys(root, file);
  if (!root.IsMap())
    throw InputError(file.string() + ": a sweep spec is a mapping (scenarios:, seeds:, ...)");
  static const std::set<std::string> kKeys = {"scenarios", "seeds",     "grid",    "set",
                                              "gates",     "generated", "variants"};
  for (const auto& kv : root) {
    if (!kv.first.IsScalar() || !kKeys.count(kv.first.Scalar())) {
      r.Fail(kv.first.IsScalar() ? kv.first.Scalar() : "<key>",
             "unknown key (scenarios, seeds, variants, grid, set, gates, generated)");
    }
  }
  SweepSpec spec;
  spec.file = file;
  if (root["generated"].IsDefined()) spec.generated = ReadGenerated(root["generated"], r);
  if (!spec.generated || root["scenarios"].IsDefined())
    spec.scenarios = ReadScenarios(root["scenarios"], r);
  for (const auto& sc : spec.scenarios) spec.scenario_names.push_back(sc.stem().string());
  const YAML::Node seeds = root["seeds"];
  if (!seeds.IsDefined()) r.Fail("seeds", "is required (e.g. seeds: 1-20)");
  spec.seeds = ParseSeedRange(Flow(seeds), file.string() + ": seeds");
  spec.variants = ReadVariants(root["variants"], r);
  spec.grid = ReadGrid(root["grid"], r);
  spec.set = ReadSet(root["set"], r);
  spec.gates = ReadGates(root["gates"], r);

  std::uint64_t trials = spec.scenarios.size() * spec.seeds.size();
  if (spec.generated)
    trials += spec.generated->seeds.size() * spec.generated->scenarios.size() * spec.seeds.size();
  if (!spec.variants.empty()) trials *= spec.variants.size();
  for (const auto& axis : spec.grid) {
    trials *= axis.values.size();
    if (trials > kMaxSweepTrials)
      r.Fail("grid", fmt::format("plans more than {} trials", kMaxSweepTrials));
  }
  if (trials > kMaxSweepTrials)
    r.Fail("seeds", fmt::format("plans more than {} trials", kMaxSweepTrials));
  return spec;
}

void ValidateSpecScenario(const SweepSpec& spec, const fs::path& sc) {
  const fs::path& file = spec.file;
  std::vector<Override> o = spec.set;
  for (const auto& v : spec.variants) {
    std::vector<Override> with = o;
    with.insert(with.end(), v.set.begin(), v.set.end());
    try {
      LoadScenario(sc, with);
    } catch (const InputError& e) {
      throw InputError(file.string() + ": variants: " + v.name + ": " + e.what());
    }
  }
  for (const auto& axis : spec.grid) {
    for (const auto& v : axis.values) {
      std::vector<Override> with = o;
      with.push_back({axis.dotted_key, v});
      try {
        LoadScenario(sc, with);
      } catch (const InputError& e) {
        throw InputError(file.string() + ": grid." + axis.dotted_key + "=" + v + ": " + e.what());
      }
    }
  }
  try {
    LoadScenario(sc, o);
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

SweepSpec LoadSweepSpec(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such sweep spec file");
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in) throw InputError(file.string() + ": cannot read the sweep spec");
  SweepSpec spec = ParseSweepSpec(ss.str(), file);
  // Every scenario loads with the overrides of every variant: a bad key fails
  // now, with the spec named, not in the middle of the sweep.
  for (const auto& sc : spec.scenarios) ValidateSpecScenario(spec, sc);
  return spec;
}

}  // namespace salsa::harness
