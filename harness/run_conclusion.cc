#include "harness/run_conclusion.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/io/junit_writer.h"
#include "harness/io/report_json.h"
#include "harness/io/summary_table.h"
#include "harness/metrics/metric_names.h"
#include "harness/run_html.h"
#include "harness/run_metrics.h"
#include "harness/run_outputs.h"

namespace salsa::harness {

int ConcludeRun(const OutputDir& out, const Scenario& sc, const slam::EkfSlam& ekf,
                const RunData& data, const RunConclusion& how) {
  ThrowIfInterrupted();
  const RunScores scores = ScoreRun(how.objects, ekf, data);
  Report report = BuildReport(sc, data, scores, how.renderer);
  if (how.amend) how.amend(report);

  // report.json (and index.html, read from it) last: a folder with a
  // report.json holds the whole run. A signal after that is too late to stop it.
  if (how.all_outputs) {
    WriteRunOutputs(out, sc, how.objects, data, scores);
  } else {
    WriteNeesCsv(out, data);
  }
  ThrowIfInterrupted();
  out.WriteText("junit.xml",
                FormatJunitXml(sc.name, report.metrics, sc.thresholds, report.failures));
  ThrowIfInterrupted();
  out.WriteJson("report.json", RunReportJson(report));
  if (how.all_outputs) {
    out.Claim(out.path() / "index.html");
    WriteRunIndexHtml(out.path(), sc.thresholds);
  }

  std::printf(
      "%s", FormatSummaryTable(ThresholdValues(report), sc.thresholds, KnownMetricNames()).c_str());
  const auto& t = data.times;
  std::printf("\n%d frames, %d scans, %.1f s simulated in %.1f s (real-time factor %.2f)\n",
              t.frames, t.scans, report.timing.simulated_s, data.wall_s,
              report.timing.real_time_factor);
  std::printf(
      "stage ms per frame: render %.1f  detect %.1f  stereo %.1f  ekf %.1f  grid %.1f (per scan)\n",
      t.render_ms / std::max(1, t.frames), t.detect_ms / std::max(1, t.frames),
      t.stereo_ms / std::max(1, t.frames), t.ekf_ms / std::max(1, t.frames),
      t.grid_ms / std::max(1, t.scans));
  for (const auto& a : report.alarms) std::printf("alarm: %s\n", a.c_str());
  std::printf("%s: %s; wrote %s\n", sc.name.c_str(),
              report.passed ? "PASSED"
                            : fmt::format("FAILED {} threshold(s)", report.failures.size()).c_str(),
              out.path().c_str());
  return report.passed ? kExitPassed : kExitThresholdMissed;
}

}  // namespace salsa::harness
