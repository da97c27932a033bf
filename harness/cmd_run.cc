// `salsa run SCENARIO`: the whole loop in the simulator, scored against ground
// truth; writes the reports and exits 0 only when every threshold holds.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <optional>

#include "harness/commands.h"
#include "harness/errors.h"
#include "harness/frontend_cache.h"
#include "harness/frontend_cache_key.h"
#include "harness/interrupt.h"
#include "harness/output_dir.h"
#include "harness/output_manifest.h"
#include "harness/pose_convert.h"
#include "harness/run_conclusion.h"
#include "harness/run_outputs.h"
#include "harness/run_pipeline.h"
#include "harness/sensor_loop.h"
#include "harness/world_loader.h"

namespace salsa::harness {
namespace {

// `run --frontend-cache DIR`: the entry for the scenario, loaded when there is
// one (a damaged one is rebuilt, with a warning). Returns what report.json's
// provenance.frontend_cache says: the folder, the entry, and whether the run
// used it (hit), built it (built) or could not use it (off, and why).
nlohmann::ordered_json OpenFrontEndCache(const Scenario& sc, const std::filesystem::path& dir,
                                         std::optional<FrontEndCache>* cache) {
  if (dir.empty()) return nullptr;
  // A scene that is not there is the world loader's to report (exit 2, with the path tried).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(sc.scene_path, ec)) return nullptr;
  nlohmann::ordered_json j = {{"dir", std::filesystem::absolute(dir).string()}};
  if (const auto why = FrontEndCacheUnsupported(sc)) {
    std::printf("front-end cache: off (%s)\n", why->c_str());
    j["status"] = "off";
    j["reason"] = *why;
    return j;
  }
  FrontEndKey key = [&] {
    try {
      return FrontEndKeyFor(sc);
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());
    }
  }();
  cache->emplace(dir, std::move(key));
  SensorLoop loop(sc);  // the frames and scans the run takes
  std::size_t scans = 0;
  for (Tick t; loop.Next(&t);) scans += t.laser ? 1 : 0;
  std::string problem;
  const bool hit = (*cache)->Load(loop.total_camera_frames(), scans, &problem);
  if (!problem.empty()) {
    std::fprintf(stderr, "salsa: warning: front-end cache entry %s was damaged (%s): built again\n",
                 (*cache)->entry_path().c_str(), problem.c_str());
  }
  std::printf("front-end cache: %s %s\n", hit ? "hit" : "building", (*cache)->entry_path().c_str());
  j["entry"] = (*cache)->key().hash;
  j["status"] = hit ? "hit" : "built";
  return j;
}

}  // namespace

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
  std::optional<FrontEndCache> cache;
  const nlohmann::ordered_json cache_json = OpenFrontEndCache(sc, args.frontend_cache, &cache);
  // No EGL display: the previous run's report must not stand for this one.
  sim::World world = [&] {
    try {
      return LoadScoredWorld(sc, /*render=*/!(cache && cache->hit()));
    } catch (const EnvironmentError&) {
      RemovePreviousOutputs(out_dir, owned.names, owned.inputs);
      throw;
    }
  }();
  const OutputDir out(out_dir, owned);

  // The detection panels go to the run's folder; with `--outputs report`
  // nowhere, but a cache entry being built keeps them all the same.
  const bool all = !args.report_only;
  const std::filesystem::path panel_dir =
      all ? out.path() / "detection"
          : (cache && !cache->hit() ? cache->staging_panels_path() : std::filesystem::path());
  slam::EkfSlam ekf(sc.slam, ToCore(sc.robot.start));
  const RunData data = RunPipeline(sc, world, ekf,
                                   {.detection_panels = 3,
                                    .panel_dir = panel_dir,
                                    .threads = args.threads,
                                    .before_panel_file =
                                        [&out, all](const std::filesystem::path& p) {
                                          ThrowIfInterrupted();
                                          if (all) out.Claim(p);
                                        },
                                    .frontend_cache = cache ? &*cache : nullptr});
  return ConcludeRun(out, sc, ekf, data,
                     {.objects = world.features(),
                      .renderer = world.renderer(),
                      .all_outputs = all,
                      .amend = [&](Report& report) {
                        if (!cache_json.is_null()) report.provenance["frontend_cache"] = cache_json;
                        // A hit's images were rendered by the run that built the entry.
                        if (cache && cache->hit())
                          report.provenance["renderer"] =
                              nlohmann::ordered_json::parse(cache->renderer_json());
                      }});
}

}  // namespace salsa::harness
