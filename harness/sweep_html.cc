#include "harness/sweep_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "harness/io/number_format.h"
#include "harness/metrics/metric_names.h"
#include "harness/run_html.h"
#include "harness/sweep_figures.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Num(double v, int digits = 4) {
  return HtmlEscape(FormatNumber(v, digits));
}

std::string Ci(const stats::Interval& i, int digits = 4) {
  if (std::isnan(i.lo) && std::isnan(i.hi)) return "&ndash;";
  return "[" + Num(i.lo, digits) + ", " + Num(i.hi, digits) + "]";
}

std::string Verdict(bool ok) {
  return ok ? "<span class=\"ok\">ok</span>" : "<span class=\"miss\">MISS</span>";
}

std::string StatusText(const TrialResult& r) {
  if (!r.ran) return "not_run";
  if (!r.has_report) return "failed";
  return TrialStatusName(r.status);
}

std::string StatusCell(const TrialResult& r) {
  const std::string s = StatusText(r);
  const char* cls = s == "passed" ? "ok" : (s == "missed" ? "" : "miss");
  return fmt::format("<td class=\"{}\">{}</td>", cls, HtmlEscape(s));
}

// The folder of a trial relative to the sweep, as TrialDir builds it.
std::string TrialRel(const std::string& id) {
  return "trials/" + id;
}

bool VariantOk(const VariantSummary& v) {
  bool ok = v.failed == 0 && v.not_run == 0;
  for (const auto& g : v.gates) ok = ok && g.passed;
  return ok;
}

std::vector<std::string> OrderedMetricNames(const VariantSummary& v) {
  std::vector<std::string> out;
  for (const auto& m : KnownMetricNames()) {
    if (v.metrics.count(m)) out.push_back(m);
  }
  for (const auto& [m, s] : v.metrics) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

std::string FigureHtml(const std::string& path) {
  const std::string p = HtmlEscape(path);
  return fmt::format(
      "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{0}\"></a>"
      "<figcaption>{0}</figcaption></figure>\n",
      p);
}

// The variant index of "figures/anees_<v>_<scenario>.png", or -1.
int AneesFigureVariant(const std::string& path) {
  const std::string prefix = "figures/anees_";
  if (path.rfind(prefix, 0) != 0) return -1;
  const size_t us = path.find('_', prefix.size());
  if (us == std::string::npos || us == prefix.size()) return -1;
  int v = 0;
  for (size_t i = prefix.size(); i < us; ++i) {
    if (path[i] < '0' || path[i] > '9') return -1;
    v = v * 10 + (path[i] - '0');
  }
  return v;
}

std::string SeedsText(const SweepPlan& plan) {
  std::vector<std::uint64_t> seeds;
  for (const auto& t : plan.trials) {
    if (std::find(seeds.begin(), seeds.end(), t.seed) == seeds.end()) seeds.push_back(t.seed);
  }
  std::string out;
  for (size_t i = 0; i < seeds.size(); ++i) {
    // Runs of consecutive seeds as "a-b".
    size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += j > i + 1 ? fmt::format("{}-{}", seeds[i], seeds[j]) : std::to_string(seeds[i]);
    if (j == i + 1) out += ", " + std::to_string(seeds[j]);
    i = j;
  }
  return out;
}

std::string GateBound(const SweepGate& g) {
  if (g.min && g.max)
    return fmt::format("in [{}, {}]", FormatNumber(*g.min, 4), FormatNumber(*g.max, 4));
  if (g.min) return ">= " + FormatNumber(*g.min, 4);
  if (g.max) return "<= " + FormatNumber(*g.max, 4);
  return "";
}

double Metric(const TrialResult& r, const std::string& m) {
  const auto it = r.metrics.find(m);
  return it == r.metrics.end() ? kNaN : it->second;
}

double Rtf(const TrialResult& r) {
  const auto it = r.timing.find("real_time_factor");
  return it == r.timing.end() ? Metric(r, "real_time_factor") : it->second;
}

}  // namespace

std::string FormatSweepIndexHtml(const SweepPlan& plan, const std::vector<TrialResult>& results,
                                 const std::vector<VariantSummary>& variants,
                                 const std::vector<std::string>& figures,
                                 const std::vector<std::string>& files) {
  const std::string spec = plan.spec_file.filename().string();
  bool all_ok = !variants.empty();
  for (const auto& v : variants) all_ok = all_ok && VariantOk(v);

  std::string h = HtmlPageBegin("salsa sweep: " + spec);
  h += "<h1>salsa sweep: " + HtmlEscape(spec) + "</h1>\n";
  h += fmt::format("<p><span class=\"verdict {}\">{}</span></p>\n", all_ok ? "ok" : "miss",
                   all_ok ? "every gate holds and every trial completed"
                          : "FAILED: a gate missed or a trial failed or did not run");

  // The plan.
  std::set<std::string> scenarios;
  for (const auto& t : plan.trials) scenarios.insert(t.scenario_name);
  h += "<h2>Plan</h2>\n<table>\n";
  h += "<tr><th>spec</th><td><code>" + HtmlEscape(plan.spec_file.string()) + "</code></td></tr>\n";
  h += "<tr><th>plan hash</th><td><code>" + HtmlEscape(plan.plan_hash) + "</code></td></tr>\n";
  h += fmt::format("<tr><th>trials</th><td>{}</td></tr>\n", plan.trials.size());
  h += fmt::format("<tr><th>variants</th><td>{}</td></tr>\n", plan.variants.size());
  std::string sc;
  for (const auto& s : scenarios) sc += (sc.empty() ? "" : ", ") + HtmlEscape(s);
  h += fmt::format("<tr><th>scenarios</th><td>{} ({})</td></tr>\n", scenarios.size(), sc);
  h += "<tr><th>seeds</th><td>" + HtmlEscape(SeedsText(plan)) + "</td></tr>\n";
  std::string gates;
  for (const auto& g : plan.gates)
    gates += std::string(gates.empty() ? "" : "<br>") + "<code>" + HtmlEscape(g.Name()) +
             "</code> " + HtmlEscape(GateBound(g));
  h += "<tr><th>gates</th><td>" + (gates.empty() ? std::string("none") : gates) + "</td></tr>\n";
  if (!files.empty()) {
    std::string links;
    for (const auto& f : files) {
      links += (links.empty() ? "" : " &middot; ") +
               fmt::format("<a href=\"{0}\">{0}</a>", HtmlEscape(f));
    }
    h += "<tr><th>files</th><td>" + links + "</td></tr>\n";
  }
  h += "</table>\n";

  // Overview.
  h +=
      "<h2>Variants</h2>\n<table>\n<tr><th>#</th><th>variant</th><th>planned</th><th>completed</th>"
      "<th>met thresholds</th><th>failed</th><th>not run</th><th>pass rate</th><th>95 % "
      "interval</th>"
      "<th>gates held</th><th>verdict</th></tr>\n";
  for (size_t i = 0; i < variants.size(); ++i) {
    const auto& v = variants[i];
    const auto held =
        std::count_if(v.gates.begin(), v.gates.end(), [](const GateResult& g) { return g.passed; });
    h += fmt::format(
        "<tr><td>{}</td><td><a href=\"#variant-{}\">{}</a></td><td class=\"num\">{}</td><td "
        "class=\"num\">{}</td>"
        "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td "
        "class=\"num\">{}</td>"
        "<td>{}</td><td class=\"num\">{} / {}</td><td>{}</td></tr>\n",
        i + 1, i, HtmlEscape(v.name), v.planned, v.completed, v.passed, v.failed, v.not_run,
        Num(v.pass_rate, 3), Ci(v.pass_rate_ci, 3), held, v.gates.size(), Verdict(VariantOk(v)));
  }
  h += "</table>\n";

  // The sweep-wide figures.
  std::string overview_figures;
  for (const auto& f : figures) {
    if (AneesFigureVariant(f) < 0) overview_figures += FigureHtml(f);
  }
  if (!overview_figures.empty()) h += "<h2>Figures</h2>\n" + overview_figures;

  // Per variant.
  for (size_t i = 0; i < variants.size(); ++i) {
    const auto& v = variants[i];
    h += fmt::format("<h2 id=\"variant-{}\">Variant {}: {}</h2>\n", i, i + 1, HtmlEscape(v.name));
    if (i < plan.variants.size() && !plan.variants[i].overrides.empty()) {
      std::string o;
      for (const auto& ov : plan.variants[i].overrides)
        o += (o.empty() ? "" : " ") +
             fmt::format("<code>--set {}</code>", HtmlEscape(ov.dotted_key + "=" + ov.value));
      h += "<p>overrides: " + o + "</p>\n";
    }
    h += fmt::format(
        "<p>{} trials planned, {} completed, {} met their own thresholds, {} failed, {} did not "
        "run; "
        "pass rate <b>{}</b> (95 % Wilson interval {}).</p>\n",
        v.planned, v.completed, v.passed, v.failed, v.not_run, Num(v.pass_rate, 3),
        Ci(v.pass_rate_ci, 3));

    h += "<h3>Gates</h3>\n";
    if (v.gates.empty()) {
      h += "<p class=\"muted\">No gates.</p>\n";
    } else {
      h += "<table>\n<tr><th>gate</th><th>value</th><th>95 % "
           "interval</th><th>bound</th><th>result</th>"
           "<th>detail</th></tr>\n";
      for (const auto& g : v.gates) {
        h += fmt::format(
            "<tr><td><code>{}</code></td><td class=\"num\">{}</td><td>{}</td><td>{}</td><td>{}</td>"
            "<td>{}</td></tr>\n",
            HtmlEscape(g.name), Num(g.value), Ci(g.interval), HtmlEscape(g.bound),
            Verdict(g.passed), HtmlEscape(g.detail));
      }
      h += "</table>\n";
    }

    if (!v.failed_trials.empty()) {
      h += "<h3>Failed trials</h3>\n<ul>\n";
      for (const auto& f : v.failed_trials) h += "<li><code>" + HtmlEscape(f) + "</code></li>\n";
      h += "</ul>\n";
    }

    if (!v.anees.empty()) {
      h += "<h3>Monte-Carlo ANEES "
           "(pose)</h3>\n<table>\n<tr><th>scenario</th><th>runs</th><th>ticks</th>"
           "<th>time-average ANEES</th><th>95 % bounds</th><th>ticks in "
           "bounds</th><th>result</th></tr>\n";
      for (const auto& a : v.anees) {
        h += fmt::format(
            "<tr><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td "
            "class=\"num\">{}</td>"
            "<td>{}</td><td class=\"num\">{}</td><td>{}</td></tr>\n",
            HtmlEscape(a.scenario), a.runs, a.steps, Num(a.anees_mean), Ci(a.bounds),
            Num(a.steps_in_bounds_frac, 3), Verdict(a.within()));
      }
      h += "</table>\n";
      for (const auto& f : figures) {
        if (AneesFigureVariant(f) == static_cast<int>(i)) h += FigureHtml(f);
      }
    }

    h += "<h3>Metrics</h3>\n";
    if (v.metrics.empty()) {
      h += "<p class=\"muted\">No trial of this variant has a report.</p>\n";
    } else {
      h += "<table>\n<tr><th>metric</th><th>n</th><th>nan</th><th>mean</th><th>mean 95 "
           "%</th><th>sd</th>"
           "<th>median</th><th>median 95 "
           "%</th><th>p10</th><th>p90</th><th>min</th><th>max</th></tr>\n";
      for (const auto& m : OrderedMetricNames(v)) {
        const MetricStats& s = v.metrics.at(m);
        h += fmt::format(
            "<tr><td><code>{}</code></td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
            "<td class=\"num\">{}</td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
            "<td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
            "<td class=\"num\">{}</td></tr>\n",
            HtmlEscape(m), s.summary.n, s.nan, Num(s.summary.mean), Ci(s.mean_ci),
            Num(s.summary.sd), Num(s.summary.median), Ci(s.median_ci), Num(s.summary.p10),
            Num(s.summary.p90), Num(s.summary.min), Num(s.summary.max));
      }
      h += "</table>\n";
    }
  }

  // Every trial.
  std::vector<std::string> columns = SweepFigureMetrics(plan);
  for (const char* m : {"final_position_error_m", "ate_rmse_m"}) {
    if (std::find(columns.begin(), columns.end(), m) == columns.end()) columns.push_back(m);
  }
  h += "<h2>Trials</h2>\n<table>\n<tr><th>#</th><th>id</th><th>variant</th><th>scenario</"
       "th><th>seed</th>"
       "<th>exit</th><th>status</th>";
  for (const auto& c : columns) h += "<th>" + HtmlEscape(c) + "</th>";
  h += "<th>real_time_factor</th></tr>\n";
  for (const auto& r : results) {
    if (!r.trial) continue;
    const SweepTrial& t = *r.trial;
    std::string id = "<code>" + HtmlEscape(t.id) + "</code>";
    if (r.has_report) {
      id = fmt::format("<a href=\"{}/report.json\">{}</a>", HtmlEscape(TrialRel(t.id)), id);
    } else if (r.ran) {
      id = fmt::format("<a href=\"{}/trial.json\">{}</a>", HtmlEscape(TrialRel(t.id)), id);
    }
    const std::string variant = t.variant >= 0 && t.variant < static_cast<int>(plan.variants.size())
                                    ? plan.variants[t.variant].name
                                    : std::to_string(t.variant);
    h += fmt::format(
        "<tr><td class=\"num\">{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"num\">{}</td>"
        "<td class=\"num\">{}</td>{}",
        t.index, id, HtmlEscape(variant), HtmlEscape(t.scenario_name), t.seed,
        r.ran ? std::to_string(r.exit_code) : "", StatusCell(r));
    for (const auto& c : columns) {
      h += "<td class=\"num\">" + (r.has_report ? Num(Metric(r, c)) : std::string()) + "</td>";
    }
    h += "<td class=\"num\">" + (r.has_report ? Num(Rtf(r), 3) : std::string()) + "</td></tr>\n";
  }
  h += "</table>\n";
  return h + HtmlPageEnd();
}

void WriteSweepIndexHtml(const OutputDir& out, const SweepPlan& plan,
                         const std::vector<TrialResult>& results,
                         const std::vector<VariantSummary>& variants,
                         const std::vector<std::string>& figures) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const char* f : {"plan.json", "summary.json", "trials.csv", "timing.csv", "junit.xml"}) {
    if (fs::is_regular_file(out.path() / f, ec)) files.push_back(f);
  }
  out.WriteText("index.html", FormatSweepIndexHtml(plan, results, variants, figures, files));
}

}  // namespace salsa::harness
