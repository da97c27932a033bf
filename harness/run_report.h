// The Report of one `salsa run` (report.json, DESIGN.md): the run's metrics,
// the scenario's thresholds checked against them and against the timing values
// a threshold may name (timing.real_time_factor), the timing and the provenance.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/io/report_json.h"
#include "harness/run_data.h"
#include "harness/run_metrics.h"
#include "harness/scenario.h"
#include "sim/egl_context.h"

namespace salsa::harness {

// The values thresholds are checked against: every metric, and each timing
// metric (TimingMetrics(), timing.<key>) from report.timing.
std::map<std::string, double> ThresholdValues(const Report& report);

// scores.metrics as the metrics; timing from data (real_time_factor = simulated
// over wall seconds, NaN when no wall time passed); failures
// CheckThresholds(ThresholdValues(report), scenario.thresholds); provenance
// ProvenanceJson(scenario, renderer).
Report BuildReport(const Scenario& scenario, const RunData& data, const RunScores& scores,
                   const sim::RendererInfo& renderer);

// The alarms of a run from its metrics (Report::alarms): a NEES spike
// (nees_pose_spikes > 0) raises one.
std::vector<std::string> RunAlarms(const std::map<std::string, double>& metrics);

// report.json's document: ReportToJson with the metrics in KnownMetricNames() order.
nlohmann::ordered_json RunReportJson(const Report& report);

}  // namespace salsa::harness
