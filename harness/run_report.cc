#include "harness/run_report.h"

#include <fmt/format.h>

#include <cmath>

#include "harness/metrics/metric_names.h"
#include "harness/provenance.h"

namespace salsa::harness {

std::map<std::string, double> ThresholdValues(const Report& r) {
  std::map<std::string, double> values = r.metrics;
  for (const auto& [key, value] : TimingScalars(r.timing)) {
    const std::string name = std::string(kTimingMetricPrefix) + key;
    if (IsTimingMetric(name)) values[name] = value;
  }
  return values;
}

Report BuildReport(const Scenario& sc, const RunData& data, const RunScores& scores,
                   const sim::RendererInfo& renderer) {
  Report r;
  r.scenario = sc.name;
  r.seed = sc.seed;
  r.metrics = scores.metrics;
  r.timing.wall_s = data.wall_s;
  r.timing.simulated_s = data.t_s.empty() ? 0.0 : data.t_s.back();
  r.timing.real_time_factor = data.wall_s > 0 ? r.timing.simulated_s / data.wall_s : std::nan("");
  r.timing.threads = data.threads;
  r.timing.camera_frames = data.camera_frames;
  r.timing.stage_ms = {{"render", data.times.render_ms},
                       {"detect", data.times.detect_ms},
                       {"stereo", data.times.stereo_ms},
                       {"ekf", data.times.ekf_ms},
                       {"grid", data.times.grid_ms}};
  r.failures = CheckThresholds(ThresholdValues(r), sc.thresholds);
  r.passed = r.failures.empty();
  r.alarms = RunAlarms(r.metrics);
  r.provenance = ProvenanceJson(sc, renderer);
  return r;
}

std::vector<std::string> RunAlarms(const std::map<std::string, double>& metrics) {
  std::vector<std::string> alarms;
  const auto spikes = metrics.find("nees_pose_spikes");
  if (spikes != metrics.end() && spikes->second > 0) {
    const auto first = metrics.find("nees_pose_first_spike_s");
    alarms.push_back(fmt::format(
        "the pose estimate left its 99.9 % chi-square bound on {:g} steps from {:g} s on "
        "(nees_pose_spikes): it, and the map built on it, disagree with the truth by far more "
        "than the filter believes (a kidnap, or a fault the filter does not model)",
        spikes->second, first != metrics.end() ? first->second : std::nan("")));
  }
  return alarms;
}

nlohmann::ordered_json RunReportJson(const Report& report) {
  ReportJsonOptions o;
  o.metric_order = KnownMetricNames();
  return ReportToJson(report, o);
}

}  // namespace salsa::harness
