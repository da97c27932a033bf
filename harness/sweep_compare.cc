#include "harness/sweep_compare.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "harness/errors.h"
#include "harness/io/number_format.h"
#include "harness/metrics/metric_names.h"
#include "harness/output_dir.h"
#include "harness/stats/descriptive.h"
#include "harness/sweep_results.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string PairKey(const SweepPlan& plan, const SweepTrial& t) {
  return plan.variants[t.variant].name + "\n" + t.scenario_name + "\n" + std::to_string(t.seed);
}

bool Usable(const TrialResult& r) {
  return r.ran && r.has_report && r.status != TrialStatus::kFailed;
}

std::vector<std::string> DefaultMetrics(const SweepPlan& base) {
  std::vector<std::string> out;
  for (const auto& g : base.gates) {
    if (IsKnownMetric(g.metric) && std::find(out.begin(), out.end(), g.metric) == out.end())
      out.push_back(g.metric);
  }
  if (out.empty()) {
    out = {"final_position_error_m", "final_heading_error_deg", "ate_rmse_m",
           "landmark_rmse_m",        "detection_precision",     "detection_recall"};
  }
  return out;
}

ordered_json Num(double v) {
  return std::isfinite(v) ? ordered_json(RoundToSignificant(v, 9)) : ordered_json();
}

std::string Signed(double v) {
  if (!std::isfinite(v)) return "n/a";
  return (v > 0 ? "+" : "") + FormatNumber(v, 3);
}

}  // namespace

CompareResult CompareSweeps(const fs::path& base_dir, const fs::path& new_dir,
                            const CompareOptions& options) {
  const SweepPlan base_plan = ReadPlan(base_dir), new_plan = ReadPlan(new_dir);
  const auto base = ReadTrialResults(base_dir, base_plan);
  const auto cand = ReadTrialResults(new_dir, new_plan);
  std::map<std::string, const TrialResult*> base_by_key;
  for (const auto& r : base) base_by_key[PairKey(base_plan, *r.trial)] = &r;
  std::vector<std::pair<const TrialResult*, const TrialResult*>> pairs;
  for (const auto& r : cand) {
    const auto it = base_by_key.find(PairKey(new_plan, *r.trial));
    if (it != base_by_key.end()) pairs.push_back({it->second, &r});
  }
  CompareResult result;
  result.pairs = static_cast<int>(pairs.size());
  if (pairs.empty()) {
    throw InputError(base_dir.string() + " and " + new_dir.string() +
                     ": no trial in common (trials pair by variant, scenario and seed)");
  }
  const std::vector<std::string> metrics =
      options.metrics.empty() ? DefaultMetrics(base_plan) : options.metrics;
  for (const auto& [m, tol] : options.tolerances) {
    if (std::find(metrics.begin(), metrics.end(), m) == metrics.end()) {
      throw InputError("--tolerance " + m + ": not a compared metric");
    }
  }
  for (const auto& requested : metrics) {
    // A wall-clock value (timing.real_time_factor, or its bare old name) is
    // read from the trials' timing, every other name from their metrics.
    const bool timing = IsTimingMetric(requested);
    if (!IsKnownMetric(requested) && !timing) {
      throw InputError(
          "--metric " + requested +
          ": unknown metric (see `salsa run --help`; wall-clock values as timing.<key>)");
    }
    const std::string name = ThresholdMetricName(requested);
    const std::string key = timing ? name.substr(kTimingMetricPrefix.size()) : name;
    MetricComparison mc;
    mc.metric = name;
    mc.higher_is_better = MetricHigherIsBetter(name);
    if (auto it = options.tolerances.find(requested); it != options.tolerances.end())
      mc.tolerance = it->second;
    std::vector<double> b, c;
    for (const auto& [rb, rc] : pairs) {
      const auto& from_b = timing ? rb->timing : rb->metrics;
      const auto& from_c = timing ? rc->timing : rc->metrics;
      const auto ib = from_b.find(key), ic = from_c.find(key);
      if (!Usable(*rb) || !Usable(*rc) || ib == from_b.end() || ic == from_c.end() ||
          !std::isfinite(ib->second) || !std::isfinite(ic->second)) {
        ++mc.unpaired;
        continue;
      }
      b.push_back(ib->second);
      c.push_back(ic->second);
    }
    mc.base_median = stats::Median(b);
    mc.new_median = stats::Median(c);
    mc.paired = stats::ComparePaired(b, c);
    mc.verdict = stats::Judge(mc.paired, !mc.higher_is_better, mc.tolerance);
    if (mc.verdict == stats::Verdict::kWorse) result.exit_code = kExitThresholdMissed;
    result.metrics.push_back(mc);
  }

  ordered_json list = ordered_json::array();
  for (const auto& m : result.metrics) {
    list.push_back(
        {{"metric", m.metric},
         {"better", m.higher_is_better ? "higher" : "lower"},
         {"pairs", m.paired.n},
         {"unpaired", m.unpaired},
         {"base_median", Num(m.base_median)},
         {"new_median", Num(m.new_median)},
         {"median_difference", Num(m.paired.median_difference)},
         {"median_difference_ci95",
          {Num(m.paired.median_difference_ci.lo), Num(m.paired.median_difference_ci.hi)}},
         {"wilcoxon_p", Num(m.paired.test.p_value)},
         {"wilcoxon_exact", m.paired.test.exact},
         {"tolerance", m.tolerance},
         {"verdict", stats::VerdictName(m.verdict)}});
  }
  const OutputDir out(options.out_dir.empty() ? new_dir : options.out_dir);
  out.WriteJson("compare.json", {{"format", "salsa-sweep-compare-1"},
                                 {"base", base_dir.string()},
                                 {"new", new_dir.string()},
                                 {"pairs", result.pairs},
                                 {"worse", result.exit_code != 0},
                                 {"metrics", list}});
  const std::string md = FormatCompareMarkdown(base_dir.string(), new_dir.string(), result);
  out.WriteText("compare.md", md);
  std::fputs(md.c_str(), stdout);
  return result;
}

std::string FormatCompareMarkdown(const std::string& base, const std::string& candidate,
                                  const CompareResult& r) {
  std::string s = fmt::format("### salsa sweep compare: `{}` → `{}` ({} paired trials)\n\n", base,
                              candidate, r.pairs);
  s += "| metric | better | base median | new median | Δ median (95 % CI) | Wilcoxon p | verdict "
       "|\n";
  s += "|---|---|---|---|---|---|---|\n";
  for (const auto& m : r.metrics) {
    const auto& ci = m.paired.median_difference_ci;
    s += fmt::format(
        "| {} | {} | {} | {} | {} [{}, {}] | {} | **{}**{} |\n", m.metric,
        m.higher_is_better ? "higher" : "lower", FormatNumber(m.base_median, 4),
        FormatNumber(m.new_median, 4), Signed(m.paired.median_difference), Signed(ci.lo),
        Signed(ci.hi), FormatNumber(m.paired.test.p_value, 3), stats::VerdictName(m.verdict),
        m.tolerance > 0 ? fmt::format(" (tolerance {})", FormatNumber(m.tolerance)) : "");
  }
  s += r.exit_code == 0
           ? "\nNo metric is worse beyond its tolerance (p < 0.05).\n"
           : "\nWORSE: at least one metric is worse beyond its tolerance (p < 0.05).\n";
  return s;
}

}  // namespace salsa::harness
