// `salsa replay DATASET`: the core (detect -> stereo -> EKF -> grids) on a
// folder written by `salsa record`, without MuJoCo or EGL, scored against the
// dataset's truth with the same metrics and outputs as `salsa run`. The
// recording fixes what the sensors saw (scene, path, camera, laser, drive,
// odometry noise, seed, faults, the truth grid's cells); a --set may change
// only what the core makes of it.
#include <opencv2/core/utility.hpp>

#include <array>
#include <cstdlib>
#include <optional>
#include <string>

#include "harness/commands.h"
#include "harness/dataset_format.h"
#include "harness/dataset_reader.h"
#include "harness/errors.h"
#include "harness/interrupt.h"
#include "harness/output_dir.h"
#include "harness/pose_convert.h"
#include "harness/replay_pipeline.h"
#include "harness/run_conclusion.h"
#include "harness/run_outputs.h"

namespace salsa::harness {
namespace {

namespace fs = std::filesystem;

// Why a --set cannot apply to a replay, or nullopt.
std::optional<std::string> FixedByRecording(const Override& o) {
  static const std::array<const char*, 6> kFree = {"detector", "stereo",     "slam",
                                                   "oracle",   "thresholds", "description"};
  const std::string& k = o.dotted_key;
  const std::string top = k.substr(0, k.find('.'));
  if (top == "grid" && k != "grid" && k != "grid.cell_m") return std::nullopt;
  for (const char* free : kFree)
    if (top == free) return std::nullopt;
  return "--set " + k +
         ": the recording fixes it (replay may change detector.*, stereo.*, slam.*, oracle.*, "
         "grid.* but grid.cell_m, thresholds and description; record again to change the rest)";
}

// The feature objects where they are at the end of the recording.
std::vector<sim::FeatureObject> ObjectsAtEnd(const DatasetStreams& s) {
  std::vector<sim::FeatureObject> objects = s.objects;
  for (const auto& [tick, moves] : s.moved)
    for (const auto& [object, position] : moves) objects[object].position_world = position;
  return objects;
}

}  // namespace

int RunReplay(const CommonArgs& args) {
  for (const auto& o : args.overrides)
    if (const auto why = FixedByRecording(o)) throw InputError(*why);
  const DatasetIndex index = ReadDatasetIndex(args.scenario);
  const Scenario sc = LoadDatasetScenario(index, args.overrides);
  if (args.threads == 1) cv::setNumThreads(1);  // OpenCV's pool off, as `run --threads 1`
  const fs::path out_dir =
      args.out_dir.empty() ? DefaultOutDir(index.scenario_name, "replay") : args.out_dir;
  std::error_code ec;
  if (fs::exists(out_dir, ec) && fs::equivalent(out_dir, index.dir, ec))
    throw InputError(out_dir.string() +
                     ": is the dataset itself; a replay writes its outputs elsewhere (--out)");
  const OwnedOutputs owned{{index.dir / "scenario.yaml", index.dir / "index.json"},
                           RunOutputNames()};
  for (const auto& name : owned.names) {
    for (const auto& input : owned.inputs) RefuseOverwritingInput(out_dir, name, input);
  }
  const DatasetStreams streams = ReadDatasetStreams(index, sc);
  const OutputDir out(out_dir, owned);

  const bool all = !args.report_only;
  slam::EkfSlam ekf(sc.slam, ToCore(sc.robot.start));
  const RunData data =
      RunRecordedPipeline(sc, index, streams, ekf,
                          {.detection_panels = 3,
                           .panel_dir = all ? out.path() / "detection" : fs::path(),
                           .threads = args.threads,
                           .before_panel_file =
                               [&out](const fs::path& p) {
                                 ThrowIfInterrupted();
                                 out.Claim(p);
                               },
                           .frontend_cache = nullptr});
  const std::vector<sim::FeatureObject> objects = ObjectsAtEnd(streams);
  const sim::RendererInfo no_renderer;  // the recording's, below
  return ConcludeRun(out, sc, ekf, data,
                     {.objects = objects,
                      .renderer = no_renderer,
                      .all_outputs = all,
                      .amend = [&](Report& report) {
                        report.provenance["renderer"] = index.renderer;
                        report.provenance["replay"] = {
                            {"dataset", fs::absolute(index.dir).lexically_normal().string()},
                            {"format", kDatasetFormat}};
                      }});
}

}  // namespace salsa::harness
