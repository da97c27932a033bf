#include "harness/io/report_json.h"

#include <cassert>
#include <cmath>
#include <set>

#include "harness/io/number_format.h"

namespace salsa::harness {
namespace {

using nlohmann::ordered_json;

ordered_json Number(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  const double r = RoundToSignificant(v, digits);
  if (r == std::trunc(r) && std::abs(r) < 1e15) return static_cast<std::int64_t>(r);
  return r;
}

}  // namespace

std::vector<std::pair<std::string, double>> TimingScalars(const ReportTiming& t) {
  return {{"wall_s", t.wall_s},
          {"simulated_s", t.simulated_s},
          {"real_time_factor", t.real_time_factor}};
}

ordered_json ReportToJson(const Report& report, const ReportJsonOptions& o) {
  assert(o.significant_digits >= 1 && o.significant_digits <= 17);
  const int d = o.significant_digits;
  const auto keep = [&](const std::string& metric) {
    return o.include_timing || !metric.starts_with("timing.");
  };

  ordered_json j;
  j["scenario"] = report.scenario;
  j["seed"] = report.seed;
  j["passed"] = report.passed;
  j["failures"] = ordered_json::array();
  for (const Failure& f : report.failures) {
    if (!keep(f.metric)) continue;
    ordered_json fj;
    fj["metric"] = f.metric;
    fj["value"] = Number(f.value, d);
    fj["bound"] = Number(f.bound, d);
    j["failures"].push_back(std::move(fj));
  }
  j["alarms"] = report.alarms;

  ordered_json metrics = ordered_json::object();
  std::set<std::string> written;
  for (const std::string& name : o.metric_order) {
    const auto it = report.metrics.find(name);
    if (it == report.metrics.end() || !written.insert(name).second) continue;
    metrics[name] = Number(it->second, d);
  }
  for (const auto& [name, value] : report.metrics) {
    if (written.count(name)) continue;
    metrics[name] = Number(value, d);
  }
  j["metrics"] = std::move(metrics);

  if (o.include_timing) {
    ordered_json t;
    for (const auto& [key, value] : TimingScalars(report.timing)) t[key] = Number(value, d);
    t["stage_ms"] = ordered_json::object();
    for (const auto& [stage, ms] : report.timing.stage_ms) t["stage_ms"][stage] = Number(ms, d);
    if (report.timing.threads > 0) t["threads"] = report.timing.threads;
    if (report.timing.camera_frames > 0) t["camera_frames"] = report.timing.camera_frames;
    j["timing"] = std::move(t);
  }

  j["provenance"] = report.provenance;
  return j;
}

std::string FormatReportJson(const Report& report, const ReportJsonOptions& options) {
  return ReportToJson(report, options).dump(2) + "\n";
}

}  // namespace salsa::harness
