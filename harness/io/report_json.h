// report.json, the result of `salsa run` (DESIGN.md, "report.json"):
//   { scenario, seed, passed, failures: [ {metric, value, bound} ],
//     metrics: {...}, timing: {wall_s, simulated_s, real_time_factor, stage_ms: {...}, threads,
//     camera_frames}, provenance: {version, renderer: {egl_platform, ...}, seed, seed_streams:
//     {...}} }
// Keys in that fixed order (nlohmann::ordered_json); metrics in the caller's
// order, then any others by name; stage_ms by name; provenance as given. Every
// number of failures, metrics and timing rounded to `significant_digits`
// (RoundToSignificant), integral values written as integers, NaN and
// infinities as null. Metrics are a pure function of (scenario, seed): two
// runs of one scenario and seed give the same bytes except under `timing` (and
// a failure on a timing value, `timing.<key>`), and
// ReportJsonOptions::include_timing = false drops those for comparing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "harness/io/thresholds.h"

namespace salsa::harness {

struct ReportTiming {
  double wall_s = 0.0;                     // wall-clock time of the run
  double simulated_s = 0.0;                // simulated time covered
  double real_time_factor = 0.0;           // simulated_s / wall_s
  std::map<std::string, double> stage_ms;  // per stage: render, detect, stereo, ekf, grid
  int threads = 0;        // the pipeline's threads (run --threads); 0: not recorded
  int camera_frames = 0;  // the camera frames processed (stage_ms / camera_frames: per frame)
};

// The scalars of `timing` by key, in report.json's order: wall_s, simulated_s,
// real_time_factor. A threshold on `timing.<key>` is checked against these.
std::vector<std::pair<std::string, double>> TimingScalars(const ReportTiming& timing);

struct Report {
  std::string scenario;
  std::uint64_t seed = 0;
  bool passed = false;
  std::vector<Failure> failures;  // CheckThresholds
  // What the run found wrong beyond its thresholds, one sentence each, e.g.
  // the pose estimate far off its own bounds (a kidnap?). Pass or fail alike.
  std::vector<std::string> alarms;
  std::map<std::string, double> metrics;  // name -> value; NaN for undefined
  ReportTiming timing;
  // What made the numbers, in the shape every command writes it
  // (harness/provenance.h, ProvenanceJson); written as it is.
  nlohmann::ordered_json provenance = nlohmann::ordered_json::object();
};

struct ReportJsonOptions {
  bool include_timing = true;  // false: no `timing`, nor failures on `timing.<key>`
  int significant_digits = 6;  // for every number, [1, 17]
  // Metric order in the file (typically KnownMetricNames()); unlisted metrics
  // follow by name.
  std::vector<std::string> metric_order;
};

nlohmann::ordered_json ReportToJson(const Report& report, const ReportJsonOptions& options = {});

// ReportToJson(...).dump(2) and a final newline.
std::string FormatReportJson(const Report& report, const ReportJsonOptions& options = {});

}  // namespace salsa::harness
