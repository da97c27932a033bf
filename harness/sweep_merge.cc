#include "harness/sweep_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include <cmath>
#include <cstdio>

#include "harness/errors.h"
#include "harness/io/csv_writer.h"
#include "harness/io/junit_writer.h"
#include "harness/io/number_format.h"
#include "harness/io/report_json.h"
#include "harness/metrics/metric_names.h"
#include "harness/output_dir.h"
#include "harness/sweep_figures.h"
#include "harness/sweep_html.h"

namespace salsa::harness {
namespace {

std::string StatusText(const TrialResult& r) {
  if (!r.ran) return "not_run";
  if (!r.has_report) return "failed";
  return TrialStatusName(r.status);
}

std::string Property(const std::string& name, const std::string& value) {
  return "        <property name=\"" + XmlEscape(name) + "\" value=\"" + XmlEscape(value) +
         "\"/>\n";
}

std::string Testcase(const std::string& variant, const std::string& name,
                     const std::string& properties, const std::string& failure) {
  std::string out = "    <testcase classname=\"sweep." + XmlEscape(variant) + "\" name=\"" +
                    XmlEscape(name) + "\">\n";
  out += "      <properties>\n" + properties + "      </properties>\n";
  if (!failure.empty()) {
    const std::string m = XmlEscape(failure);
    out += "      <failure message=\"" + m + "\" type=\"gate\">" + m + "</failure>\n";
  }
  return out + "    </testcase>\n";
}

std::string AneesCsv(const AneesGroup& a) {
  std::string out = "tick,anees_pose,lower95,upper95\n";
  for (std::size_t k = 0; k < a.anees.size(); ++k) {
    out += std::to_string(k) + "," + FormatNumber(a.anees[k]) + "," + FormatNumber(a.bounds.lo) +
           "," + FormatNumber(a.bounds.hi) + "\n";
  }
  return out;
}

void PrintSummary(const std::vector<VariantSummary>& variants) {
  for (const auto& v : variants) {
    std::printf(
        "variant %s: %d trials, %d completed, %d met their thresholds (pass rate %s, 95 %% [%s, "
        "%s])",
        v.name.c_str(), v.planned, v.completed, v.passed, FormatNumber(v.pass_rate, 3).c_str(),
        FormatNumber(v.pass_rate_ci.lo, 3).c_str(), FormatNumber(v.pass_rate_ci.hi, 3).c_str());
    if (v.failed + v.not_run > 0) std::printf("; %d failed, %d not run", v.failed, v.not_run);
    std::printf("\n");
    for (const auto& g : v.gates) {
      std::printf("  %-4s %-40s %12s  %s  (%s)\n", g.passed ? "ok" : "MISS", g.name.c_str(),
                  FormatNumber(g.value, 4).c_str(), g.bound.c_str(), g.detail.c_str());
    }
    for (const auto& f : v.failed_trials) std::printf("  failed trial %s\n", f.c_str());
  }
}

}  // namespace

std::string FormatTimingCsv(const std::vector<TrialResult>& results) {
  // report.json's timing scalars (wall_s, simulated_s, real_time_factor), then threads.
  std::vector<std::string> keys;
  for (const auto& [key, value] : TimingScalars(ReportTiming{})) keys.push_back(key);
  keys.push_back("threads");
  std::string out = "id,index";
  for (const auto& k : keys) out += "," + k;
  out += "\n";
  for (const auto& r : results) {
    if (!r.has_report) continue;
    out += r.trial->id + "," + std::to_string(r.trial->index);
    for (const auto& k : keys) {
      const auto it = r.timing.find(k);
      out += "," + (it == r.timing.end() ? std::string("nan") : FormatNumber(it->second));
    }
    out += "\n";
  }
  return out;
}

std::string FormatTrialsCsv(const SweepPlan& plan, const std::vector<TrialResult>& results) {
  const std::vector<std::string>& metrics = KnownMetricNames();
  std::string out = "id,index,variant,scenario,seed,exit_code,status";
  for (const auto& m : metrics) out += "," + m;
  out += "\n";
  for (const auto& r : results) {
    const SweepTrial& t = *r.trial;
    out += t.id + "," + std::to_string(t.index) + "," + CsvField(plan.variants[t.variant].name) +
           "," + CsvField(t.scenario_name) + "," + std::to_string(t.seed) + "," +
           (r.ran ? std::to_string(r.exit_code) : "") + "," + StatusText(r);
    for (const auto& m : metrics) {
      const auto it = r.metrics.find(m);
      out += ",";
      if (it != r.metrics.end()) out += FormatNumberExact(it->second);
    }
    out += "\n";
  }
  return out;
}

std::string FormatSweepJunit(const std::vector<VariantSummary>& variants) {
  std::string cases;
  int tests = 0, failures = 0;
  for (const auto& v : variants) {
    for (const auto& g : v.gates) {
      const std::string props = Property("value", FormatNumber(g.value)) +
                                Property("ci95_lo", FormatNumber(g.interval.lo)) +
                                Property("ci95_hi", FormatNumber(g.interval.hi)) +
                                Property("bound", g.bound) + Property("detail", g.detail);
      const std::string failure = g.passed ? ""
                                           : fmt::format("{} = {} is not {} ({})", g.name,
                                                         FormatNumber(g.value), g.bound, g.detail);
      cases += Testcase(v.name, g.name, props, failure);
      ++tests;
      failures += g.passed ? 0 : 1;
    }
    std::string failure;
    if (v.failed + v.not_run > 0) {
      failure =
          fmt::format("{} of {} trials failed and {} did not run", v.failed, v.planned, v.not_run);
      for (const auto& f : v.failed_trials) failure += "; failed: " + f;
    }
    const std::string props = Property("planned", std::to_string(v.planned)) +
                              Property("completed", std::to_string(v.completed)) +
                              Property("failed", std::to_string(v.failed)) +
                              Property("not_run", std::to_string(v.not_run));
    cases += Testcase(v.name, "trials", props, failure);
    ++tests;
    failures += failure.empty() ? 0 : 1;
  }
  const std::string counts = fmt::format(" tests=\"{}\" failures=\"{}\"", tests, failures);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"salsa sweep\"" + counts +
         ">\n  <testsuite name=\"salsa sweep\"" + counts + " errors=\"0\">\n" + cases +
         "  </testsuite>\n</testsuites>\n";
}

MergeResult MergeSweep(const std::filesystem::path& sweep_dir, bool print) {
  const SweepPlan plan = ReadPlan(sweep_dir);
  const std::vector<TrialResult> results = ReadTrialResults(sweep_dir, plan);
  MergeResult m;
  m.variants = SummariseSweep(plan, results);
  const OutputDir out(sweep_dir);
  out.WriteText("trials.csv", FormatTrialsCsv(plan, results));
  out.WriteText("timing.csv", FormatTimingCsv(results));
  // Trials run by different builds do not measure one thing: say so, loudly.
  std::set<std::string> versions;
  for (const auto& r : results) {
    if (!r.salsa_version.empty()) versions.insert(r.salsa_version);
  }
  nlohmann::ordered_json summary = SummaryJson(plan, m.variants);
  summary["salsa_versions"] = versions;
  if (versions.size() > 1 && print) {
    std::string list;
    for (const auto& v : versions) list += (list.empty() ? "" : ", ") + v;
    std::fprintf(stderr,
                 "sweep merge: warning: the trials were run by %zu different salsa builds (%s); "
                 "rerun them with one build to compare like with like\n",
                 versions.size(), list.c_str());
  }
  out.WriteJson("summary.json", summary);
  for (std::size_t v = 0; v < m.variants.size(); ++v) {
    for (const auto& a : m.variants[v].anees) {
      // A generated apartment's scenario is "apartment_<seed>/loop": one file name, no sub-folder.
      std::string name = a.scenario;
      std::replace(name.begin(), name.end(), '/', '_');
      if (!a.anees.empty()) out.WriteText(fmt::format("anees/{}_{}.csv", v, name), AneesCsv(a));
    }
  }
  out.WriteText("junit.xml", FormatSweepJunit(m.variants));
  const std::vector<std::string> figures = WriteSweepFigures(out, plan, results, m.variants);
  WriteSweepIndexHtml(out, plan, results, m.variants, figures);
  bool ok = true;
  for (const auto& v : m.variants) {
    ok = ok && v.failed == 0 && v.not_run == 0;
    for (const auto& g : v.gates) ok = ok && g.passed;
  }
  if (print) PrintSummary(m.variants);
  if (print)
    std::printf("%s; wrote %s\n",
                ok ? "sweep: every gate holds" : "sweep: FAILED (a gate missed or a trial failed)",
                sweep_dir.c_str());
  m.exit_code = ok ? kExitPassed : kExitThresholdMissed;
  return m;
}

}  // namespace salsa::harness
