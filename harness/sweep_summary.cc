#include "harness/sweep_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>

#include "harness/io/number_format.h"
#include "harness/metrics/metric_names.h"
#include "harness/stats/bootstrap.h"
#include "harness/stats/chi2_bounds.h"
#include "harness/stats/proportion.h"

namespace salsa::harness {
namespace {

using nlohmann::ordered_json;

bool Completed(const TrialResult& r) {
  return r.ran && r.has_report && r.status != TrialStatus::kFailed;
}

// `draws`: shared bootstrap draws per number of finite values (filled on demand by the caller).
MetricStats StatsOf(const std::vector<double>& all, const stats::BootstrapIndices* draws) {
  MetricStats m;
  std::vector<double> v;
  for (const double x : all) {
    if (std::isfinite(x)) {
      v.push_back(x);
    } else {
      ++m.nan;
    }
  }
  m.summary = stats::Summarise(v);
  const stats::MeanMedianCi ci = draws && draws->n() == v.size()
                                     ? stats::BootstrapMeanMedianCi(v, *draws)
                                     : stats::BootstrapMeanMedianCi(v);
  m.mean_ci = ci.mean;
  m.median_ci = ci.median;
  return m;
}

// Every metric's statistics, on up to two threads (the bootstraps dominate a
// merge); each metric is independent and seeded alike, so the result does not
// depend on the threads.
std::map<std::string, MetricStats> StatsOfAll(
    const std::map<std::string, std::vector<double>>& values) {
  std::vector<const std::pair<const std::string, std::vector<double>>*> items;
  for (const auto& kv : values) items.push_back(&kv);
  std::vector<MetricStats> out(items.size());
  // Most metrics are finite in every trial: their resamples share one set of draws.
  std::size_t n = 0;
  for (const auto* kv : items) n = std::max(n, kv->second.size());
  std::optional<stats::BootstrapIndices> draws;
  if (n > 0 && n * stats::kDefaultResamples <= 50'000'000) draws.emplace(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < items.size();) {
      std::size_t finite = 0;
      for (const double x : items[i]->second) finite += std::isfinite(x) ? 1 : 0;
      out[i] = StatsOf(items[i]->second, draws && finite == n ? &*draws : nullptr);
    }
  };
  std::thread helper(work);
  work();
  helper.join();
  std::map<std::string, MetricStats> result;
  for (std::size_t i = 0; i < items.size(); ++i) result[items[i]->first] = out[i];
  return result;
}

AneesGroup Anees(const std::string& scenario, const std::vector<const TrialResult*>& runs) {
  AneesGroup g;
  g.scenario = scenario;
  std::size_t steps = 0;
  bool first = true;
  for (const auto* r : runs) {
    if (r->nees_pose.empty()) continue;
    steps = first ? r->nees_pose.size() : std::min(steps, r->nees_pose.size());
    first = false;
    ++g.runs;
  }
  if (g.runs == 0 || steps == 0) {
    g.anees_mean = std::nan("");
    g.steps_in_bounds_frac = std::nan("");
    return g;
  }
  g.bounds = stats::AneesBounds(3, g.runs);
  int inside = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < steps; ++k) {
    double a = 0.0;
    bool finite = true;
    for (const auto* r : runs) {
      if (r->nees_pose.empty()) continue;
      finite = finite && std::isfinite(r->nees_pose[k]);
      a += r->nees_pose[k] / g.runs;
    }
    if (!finite) continue;  // a singular covariance: the exactly known start
    g.anees.push_back(a);
    sum += a;
    inside += g.bounds.Contains(a) ? 1 : 0;
  }
  g.steps = static_cast<int>(g.anees.size());
  if (g.steps == 0) {
    g.anees_mean = g.steps_in_bounds_frac = std::nan("");
    return g;
  }
  g.anees_mean = sum / g.steps;
  g.steps_in_bounds_frac = static_cast<double>(inside) / g.steps;
  return g;
}

double Statistic(const MetricStats& m, const std::string& s) {
  const auto& x = m.summary;
  if (s == "mean") return x.mean;
  if (s == "median") return x.median;
  if (s == "p10") return x.p10;
  if (s == "p90") return x.p90;
  if (s == "min") return x.min;
  if (s == "max") return x.max;
  return x.sd;
}

std::string BoundText(const SweepGate& g) {
  std::string b;
  if (g.min) b += ">= " + FormatNumber(*g.min);
  if (g.max) b += std::string(b.empty() ? "" : " and ") + "<= " + FormatNumber(*g.max);
  return b;
}

bool Within(const SweepGate& g, double v) {
  if (!std::isfinite(v)) return false;
  return (!g.min || v >= *g.min) && (!g.max || v <= *g.max);
}

GateResult Evaluate(const SweepGate& g, const VariantSummary& v) {
  GateResult r;
  r.name = g.Name();
  if (g.metric == "pass_rate") {
    r.value = v.pass_rate;
    r.interval = v.pass_rate_ci;
    r.bound = BoundText(g);
    r.passed = v.planned > 0 && Within(g, r.value);
    r.detail = fmt::format("{} of {} trials met their thresholds", v.passed, v.planned);
    return r;
  }
  if (g.metric == "anees_pose") {
    r.bound = "within its 95 % chi-square bounds";
    r.passed = !v.anees.empty();
    r.value = v.anees.size() == 1 ? v.anees[0].anees_mean : std::nan("");
    if (v.anees.size() == 1) r.interval = v.anees[0].bounds;
    for (const auto& a : v.anees) {
      r.passed = r.passed && a.within();
      r.detail +=
          fmt::format("{}{}: ANEES {} over {} runs, bounds [{}, {}]", r.detail.empty() ? "" : "; ",
                      a.scenario, FormatNumber(a.anees_mean, 4), a.runs,
                      FormatNumber(a.bounds.lo, 4), FormatNumber(a.bounds.hi, 4));
    }
    return r;
  }
  const auto it = v.metrics.find(g.metric);
  r.bound = BoundText(g);
  if (it == v.metrics.end()) {
    r.value = std::nan("");
    r.detail = "no trial reported it";
    return r;
  }
  r.value = Statistic(it->second, g.statistic);
  if (g.statistic == "mean") r.interval = it->second.mean_ci;
  if (g.statistic == "median") r.interval = it->second.median_ci;
  r.passed = Within(g, r.value);
  r.detail = fmt::format("over {} trials ({} undefined)", it->second.summary.n, it->second.nan);
  return r;
}

ordered_json Num(double v) {
  return std::isfinite(v) ? ordered_json(RoundToSignificant(v, 9)) : ordered_json();
}
ordered_json Iv(const stats::Interval& i) {
  return ordered_json::array({Num(i.lo), Num(i.hi)});
}

}  // namespace

std::vector<VariantSummary> SummariseSweep(const SweepPlan& plan,
                                           const std::vector<TrialResult>& results) {
  std::vector<VariantSummary> out(plan.variants.size());
  for (std::size_t v = 0; v < plan.variants.size(); ++v) {
    VariantSummary& s = out[v];
    s.name = plan.variants[v].name;
    std::map<std::string, std::vector<double>> values;
    std::vector<std::string> scenarios;
    std::map<std::string, std::vector<const TrialResult*>> by_scenario;
    for (const auto& r : results) {
      if (r.trial->variant != static_cast<int>(v)) continue;
      ++s.planned;
      if (!r.ran) {
        ++s.not_run;
        continue;
      }
      if (!Completed(r)) {
        ++s.failed;
        s.failed_trials.push_back(fmt::format("{} ({} seed {}, exit {})", r.trial->id,
                                              r.trial->scenario_name, r.trial->seed, r.exit_code));
        continue;
      }
      ++s.completed;
      if (r.passed) ++s.passed;
      for (const auto& [name, value] : r.metrics) {
        if (!IsTimingMetric(name)) values[name].push_back(value);
      }
      if (!by_scenario.count(r.trial->scenario_name)) scenarios.push_back(r.trial->scenario_name);
      by_scenario[r.trial->scenario_name].push_back(&r);
    }
    s.pass_rate = s.planned > 0 ? static_cast<double>(s.passed) / s.planned : std::nan("");
    if (s.planned > 0) s.pass_rate_ci = stats::WilsonInterval(s.passed, s.planned);
    s.metrics = StatsOfAll(values);
    for (const auto& sc : scenarios) s.anees.push_back(Anees(sc, by_scenario[sc]));
    for (const auto& g : plan.gates) s.gates.push_back(Evaluate(g, s));
  }
  return out;
}

ordered_json SummaryJson(const SweepPlan& plan, const std::vector<VariantSummary>& variants) {
  ordered_json vs = ordered_json::array();
  for (const auto& v : variants) {
    ordered_json metrics = ordered_json::object();
    for (const auto& name : KnownMetricNames()) {
      const auto it = v.metrics.find(name);
      if (it == v.metrics.end()) continue;
      const auto& m = it->second;
      const auto& x = m.summary;
      metrics[name] = {{"n", x.n},
                       {"nan", m.nan},
                       {"mean", Num(x.mean)},
                       {"sd", Num(x.sd)},
                       {"median", Num(x.median)},
                       {"p10", Num(x.p10)},
                       {"p90", Num(x.p90)},
                       {"min", Num(x.min)},
                       {"max", Num(x.max)},
                       {"mean_ci95", Iv(m.mean_ci)},
                       {"median_ci95", Iv(m.median_ci)}};
    }
    ordered_json anees = ordered_json::array();
    for (const auto& a : v.anees) {
      anees.push_back({{"scenario", a.scenario},
                       {"runs", a.runs},
                       {"steps", a.steps},
                       {"anees_mean", Num(a.anees_mean)},
                       {"bounds95", Iv(a.bounds)},
                       {"steps_in_bounds_frac", Num(a.steps_in_bounds_frac)},
                       {"within", a.within()}});
    }
    ordered_json gates = ordered_json::array();
    for (const auto& g : v.gates) {
      gates.push_back({{"gate", g.name},
                       {"value", Num(g.value)},
                       {"ci95", Iv(g.interval)},
                       {"bound", g.bound},
                       {"passed", g.passed},
                       {"detail", g.detail}});
    }
    vs.push_back({{"variant", v.name},
                  {"trials",
                   {{"planned", v.planned},
                    {"completed", v.completed},
                    {"passed", v.passed},
                    {"failed", v.failed},
                    {"not_run", v.not_run},
                    {"failed_trials", v.failed_trials}}},
                  {"pass_rate", {{"rate", Num(v.pass_rate)}, {"wilson_ci95", Iv(v.pass_rate_ci)}}},
                  {"gates", gates},
                  {"anees_pose", anees},
                  {"metrics", metrics}});
  }
  return {{"format", "salsa-sweep-summary-1"},
          {"plan_hash", plan.plan_hash},
          {"trials", plan.trials.size()},
          {"bootstrap",
           {{"resamples", stats::kDefaultResamples}, {"seed", stats::kDefaultBootstrapSeed}}},
          {"variants", vs}};
}

}  // namespace salsa::harness
