// `salsa run SCENARIO`: the whole loop in the simulator, scored against ground
// truth; writes the reports and exits 0 only when every threshold holds.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <opencv2/core/utility.hpp>

#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/io/junit_writer.h"
#include "harness/io/report_json.h"
#include "harness/io/summary_table.h"
#include "harness/metrics/metric_names.h"
#include "harness/output_dir.h"
#include "harness/output_manifest.h"
#include "harness/pose_convert.h"
#include "harness/run_html.h"
#include "harness/run_metrics.h"
#include "harness/run_outputs.h"
#include "harness/run_pipeline.h"
#include "harness/run_report.h"
#include "harness/world_loader.h"

namespace salsa::harness {

int RunScenario(const CommonArgs& args) {
  const Scenario sc = LoadScenario(args.scenario, args.overrides);
  if (args.threads == 1) {
    // One thread for everything: OpenCV's pool off, and Mesa rasterizing on the
    // calling thread unless LP_NUM_THREADS says otherwise (read when the EGL
    // display opens, below).
    cv::setNumThreads(1);
    setenv("LP_NUM_THREADS", "0", 0);
  }
  const std::filesystem::path out_dir =
      args.out_dir.empty() ? DefaultOutDir(sc.file, "run") : args.out_dir;
  const OwnedOutputs owned{{sc.file, sc.scene_path}, RunOutputNames()};
  // Refused before the world loads (OutputDir checks again, and clears the folder).
  for (const auto& name : owned.names) {
    for (const auto& input : owned.inputs) RefuseOverwritingInput(out_dir, name, input);
  }
  // No EGL display: the previous run's report must not stand for this one.
  sim::World world = [&] {
    try {
      return LoadScoredWorld(sc);
    } catch (const EnvironmentError&) {
      RemovePreviousOutputs(out_dir, owned.names, owned.inputs);
      throw;
    }
  }();
  const OutputDir out(out_dir, owned);

  slam::EkfSlam ekf(sc.slam, ToCore(sc.robot.start));
  const RunData data = RunPipeline(sc, world, ekf,
                                   {.detection_panels = 3,
                                    .panel_dir = out.path() / "detection",
                                    .threads = args.threads,
                                    .before_panel_file = [&out](const std::filesystem::path& p) {
                                      ThrowIfInterrupted();
                                      out.Claim(p);
                                    }});
  ThrowIfInterrupted();
  const RunScores scores = ScoreRun(world, ekf, data);
  const Report report = BuildReport(sc, data, scores, world.renderer());

  // report.json (and index.html, read from it) last: a folder with a
  // report.json holds the whole run. A signal after that is too late to stop it.
  WriteRunOutputs(out, sc, world, data, scores);
  ThrowIfInterrupted();
  out.WriteText("junit.xml",
                FormatJunitXml(sc.name, report.metrics, sc.thresholds, report.failures));
  ThrowIfInterrupted();
  out.WriteJson("report.json", RunReportJson(report));
  out.Claim(out.path() / "index.html");
  WriteRunIndexHtml(out.path(), sc.thresholds);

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
