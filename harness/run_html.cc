#include "harness/run_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/errors.h"
#include "harness/io/junit_writer.h"
#include "harness/io/number_format.h"
#include "harness/metrics/metric_names.h"
#include "harness/output_dir.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr const char* kStyle = R"css(
body { font-family: system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: 24px;
       color: #1e1e1e; background: #fff; max-width: 1400px; }
h1 { font-size: 1.5em; margin: 0 0 .3em 0; }
h2 { font-size: 1.2em; margin: 1.4em 0 .4em 0; border-bottom: 1px solid #ccc; padding-bottom: .2em; }
h3 { font-size: 1.05em; margin: 1em 0 .3em 0; }
table { border-collapse: collapse; margin: .4em 0 1em 0; font-size: .9em; }
th, td { border: 1px solid #d0d0d0; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.num { text-align: right; font-variant-numeric: tabular-nums; font-family: ui-monospace, monospace; }
tr:nth-child(even) td { background: #fafafa; }
.ok { color: #0a7a0a; font-weight: bold; }
.miss { color: #c00000; font-weight: bold; }
.verdict { font-size: 1.2em; padding: 4px 10px; border-radius: 4px; display: inline-block; }
.verdict.ok { background: #e3f5e3; }
.verdict.miss { background: #fde3e3; }
.muted { color: #666; }
figure { display: inline-block; margin: 0 16px 16px 0; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: .85em; color: #444; }
figure.thumb { margin: 0 8px 8px 0; }
figure.thumb img { width: 200px; }
figure.thumb figcaption { font-size: .75em; max-width: 200px; overflow-wrap: anywhere; }
code { font-family: ui-monospace, monospace; font-size: .95em; }
)css";

std::string Num(double v) {
  return FormatNumber(v, 6);
}

double JsonNumber(const ordered_json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::string JsonText(const ordered_json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_null()) return "null";
  if (j.is_number()) return Num(j.get<double>());
  return j.dump();
}

// Leaves of a JSON object as dotted keys.
void Flatten(const ordered_json& j, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>* out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) Flatten(v, prefix.empty() ? k : prefix + "." + k, out);
    return;
  }
  out->emplace_back(prefix, JsonText(j));
}

std::vector<std::string> SortedPngs(const fs::path& dir, const fs::path& rel_prefix) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file(ec) && e.path().extension() == ".png") {
      out.push_back((rel_prefix / e.path().filename()).generic_string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// `thumb`: shown small (the detector's stage images); the link opens it whole.
std::string Figure(const std::string& path, const std::string& caption, bool thumb) {
  const std::string p = HtmlEscape(path);
  return fmt::format(
      "<figure{2}><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>"
      "<figcaption>{1}</figcaption></figure>\n",
      p, HtmlEscape(caption), thumb ? " class=\"thumb\"" : "");
}

}  // namespace

std::string HtmlEscape(std::string_view text) {
  return XmlEscape(text);
}  // &apos; is HTML5

std::string HtmlPageBegin(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         HtmlEscape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
}

std::string HtmlPageEnd() {
  return "</body>\n</html>\n";
}

std::vector<std::string> RunFigurePaths(const fs::path& run_dir) {
  std::vector<std::string> out;
  const std::vector<std::string> known = {"map.png", "map_online.png", "map_dead_reckoning.png",
                                          "errors.png"};
  std::error_code ec;
  for (const auto& k : known) {
    if (fs::is_regular_file(run_dir / k, ec)) out.push_back(k);
  }
  for (const auto& p : SortedPngs(run_dir / "loop_closures", "loop_closures")) out.push_back(p);
  if (fs::is_directory(run_dir / "detection", ec)) {
    std::vector<std::string> frames;
    for (const auto& e : fs::directory_iterator(run_dir / "detection", ec)) {
      if (e.is_directory(ec) && e.path().filename().string().rfind("frame_", 0) == 0)
        frames.push_back(e.path().filename().string());
    }
    std::sort(frames.begin(), frames.end());
    for (const auto& f : frames) {
      for (const auto& p : SortedPngs(run_dir / "detection" / f, fs::path("detection") / f))
        out.push_back(p);
    }
  }
  for (const auto& p : SortedPngs(run_dir, "")) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

std::string FormatRunIndexHtml(const fs::path& run_dir, const std::vector<Threshold>& thresholds) {
  const fs::path report_path = run_dir / "report.json";
  std::ifstream in(report_path);
  if (!in)
    throw InputError(
        fmt::format("{}: cannot read (no report.json in the run folder)", report_path.string()));
  std::stringstream buffer;
  buffer << in.rdbuf();
  ordered_json report;
  try {
    report = ordered_json::parse(buffer.str());
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: not JSON ({})", report_path.string(), e.what()));
  }
  if (!report.is_object())
    throw InputError(fmt::format("{}: not a JSON object", report_path.string()));

  const std::string scenario = report.value("scenario", std::string("?"));
  const std::string seed = report.contains("seed") ? JsonText(report["seed"]) : "?";
  const bool passed = report.value("passed", false);
  const ordered_json metrics = report.value("metrics", ordered_json::object());
  const ordered_json failures = report.value("failures", ordered_json::array());

  std::string h = HtmlPageBegin(fmt::format("salsa run: {} seed {}", scenario, seed));
  h += "<h1>salsa run: " + HtmlEscape(scenario) + "</h1>\n";
  h += fmt::format(
      "<p>seed <code>{}</code> &middot; <span class=\"verdict {}\">{}</span> &middot; "
      "<a href=\"report.json\">report.json</a>",
      HtmlEscape(seed), passed ? "ok" : "miss",
      passed ? "PASSED: every threshold met"
             : HtmlEscape(fmt::format("FAILED {} threshold(s)", failures.size())));
  std::error_code ec;
  if (fs::is_regular_file(run_dir / "junit.xml", ec))
    h += " &middot; <a href=\"junit.xml\">junit.xml</a>";
  h += "</p>\n";

  // Thresholds.
  h += "<h2>Thresholds</h2>\n";
  const auto failure_of = [&](const std::string& metric) -> const ordered_json* {
    for (const auto& f : failures) {
      if (f.value("metric", std::string()) == metric) return &f;
    }
    return nullptr;
  };
  if (!thresholds.empty()) {
    h += "<table>\n<tr><th>metric</th><th>value</th><th>bound</th><th>result</th></tr>\n";
    for (const auto& t : thresholds) {
      // A threshold on timing.<key> reads the report's timing.
      const bool timing = t.metric.starts_with(kTimingMetricPrefix);
      const ordered_json& from = timing ? report.value("timing", ordered_json::object()) : metrics;
      const std::string key = timing ? t.metric.substr(kTimingMetricPrefix.size()) : t.metric;
      const double v = from.contains(key) ? JsonNumber(from[key]) : std::nan("");
      const bool ok = failure_of(t.metric) == nullptr;
      h += fmt::format(
          "<tr><td><code>{}</code></td><td class=\"num\">{}</td><td>{}</td><td "
          "class=\"{}\">{}</td></tr>\n",
          HtmlEscape(t.metric), HtmlEscape(Num(v)), HtmlEscape(DescribeBound(t)),
          ok ? "ok" : "miss", ok ? "pass" : "FAIL");
    }
    h += "</table>\n";
  } else if (!failures.empty()) {
    h += "<table>\n<tr><th>metric</th><th>value</th><th>bound</th><th>result</th></tr>\n";
    for (const auto& f : failures) {
      const double value = f.contains("value") ? JsonNumber(f["value"]) : std::nan("");
      const double bound = f.contains("bound") ? JsonNumber(f["bound"]) : std::nan("");
      const bool is_max = !(value < bound);  // NaN fails against the max
      h += fmt::format(
          "<tr><td><code>{}</code></td><td class=\"num\">{}</td><td>{} {}</td><td "
          "class=\"miss\">FAIL</td></tr>\n",
          HtmlEscape(f.value("metric", std::string("?"))),
          HtmlEscape(f.contains("value") ? JsonText(f["value"]) : "?"),
          is_max ? "&lt;=" : "&gt;=", HtmlEscape(f.contains("bound") ? JsonText(f["bound"]) : "?"));
    }
    h += "</table>\n";
  } else {
    h += "<p class=\"muted\">No threshold missed (the scenario's bounds are in its file).</p>\n";
  }

  // Figures.
  const std::vector<std::string> figures = RunFigurePaths(run_dir);
  h += "<h2>Figures</h2>\n";
  if (figures.empty()) h += "<p class=\"muted\">No figure in this folder.</p>\n";
  std::string group;
  for (const auto& f : figures) {
    const std::string g = f.find('/') == std::string::npos ? "" : f.substr(0, f.rfind('/'));
    if (g != group) {
      h += "<h3>" + HtmlEscape(g) + "</h3>\n";
      group = g;
    }
    const bool thumb = g.rfind("detection/", 0) == 0 && f.find("panel") == std::string::npos;
    h += Figure(f, thumb ? f.substr(f.rfind('/') + 1) : f, thumb);
  }

  // Metrics.
  h += "<h2>Metrics</h2>\n<table>\n<tr><th>metric</th><th>value</th></tr>\n";
  for (const auto& [k, v] : metrics.items()) {
    h += fmt::format("<tr><td><code>{}</code></td><td class=\"num\">{}</td></tr>\n", HtmlEscape(k),
                     HtmlEscape(JsonText(v)));
  }
  h += "</table>\n";

  // Timing and provenance.
  for (const char* section : {"timing", "provenance"}) {
    if (!report.contains(section)) continue;
    std::vector<std::pair<std::string, std::string>> rows;
    Flatten(report[section], "", &rows);
    h += fmt::format("<h2>{}</h2>\n<table>\n",
                     section == std::string("timing") ? "Timing" : "Provenance");
    for (const auto& [k, v] : rows) {
      h += fmt::format("<tr><td><code>{}</code></td><td>{}</td></tr>\n", HtmlEscape(k),
                       HtmlEscape(v));
    }
    h += "</table>\n";
  }
  return h + HtmlPageEnd();
}

void WriteRunIndexHtml(const fs::path& run_dir, const std::vector<Threshold>& thresholds) {
  const OutputDir out(run_dir);
  out.WriteText("index.html", FormatRunIndexHtml(run_dir, thresholds));
}

}  // namespace salsa::harness
