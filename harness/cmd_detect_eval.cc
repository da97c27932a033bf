// `salsa detect-eval SCENARIO`: renders the scenario's camera frames along its
// path and scores the detector against the truth masks, side by side with
// three baselines that share its candidates and selection rule:
//   all_candidates   every candidate kept (no saliency selection)
//   spectral_residual  OpenCV contrib's StaticSaliencySpectralResidual map
//   fine_grained       OpenCV contrib's StaticSaliencyFineGrained map
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <cstdio>

#include "core/pipeline/frame_step.h"
#include "core/saliency/candidates.h"
#include "core/saliency/saliency_map.h"
#include "core/saliency/selection.h"
#include "harness/commands.h"
#include "harness/detection_scoring.h"
#include "harness/errors.h"
#include "harness/fault_injector.h"
#include "harness/interrupt.h"
#include "harness/io/number_format.h"
#include "harness/output_dir.h"
#include "harness/progress.h"
#include "harness/provenance.h"
#include "harness/sensor_loop.h"
#include "harness/stereo_rig_for.h"
#include "harness/world_loader.h"

namespace salsa::harness {
namespace {

saliency::DetectionResult KeepAll(const saliency::DetectionResult& r) {
  saliency::DetectionResult all = r;
  all.features.clear();
  // Every candidate kept: a threshold of zero on both tests.
  for (auto& c : all.candidates) c.selected = true;
  all.num_selected = static_cast<int>(all.candidates.size());
  for (std::size_t i = 0; i < all.candidates.size(); ++i) {
    saliency::SalientFeature f;
    f.mask = all.candidates[i].mask;
    f.bbox = all.candidates[i].bbox;
    f.candidate_index = static_cast<int>(i);
    all.features.push_back(f);
  }
  return all;
}

std::string Fmt(double v) {
  return std::isfinite(v) ? fmt::format("{:.3f}", v) : "n/a";
}

nlohmann::ordered_json Summary(const DetectionMetrics& m) {
  return {{"detection_precision", RoundToSignificant(m.detection_precision, 6)},
          {"detection_recall", RoundToSignificant(m.detection_recall, 6)},
          {"features_per_frame", RoundToSignificant(m.features_per_frame, 6)},
          {"features", m.features},
          {"true_positive_features", m.true_positive_features}};
}

}  // namespace

int RunDetectEval(const CommonArgs& args) {
  const Scenario sc = LoadScenario(args.scenario, args.overrides);
  sim::World world = LoadScoredWorld(sc);
  SensorLoop loop(sc);
  FaultInjector faults(sc);  // image faults and moved objects act here as in `run`
  const OutputDir out(args.out_dir.empty() ? DefaultOutDir(sc.file, "detect-eval") : args.out_dir,
                      {{sc.file, sc.scene_path}, {"detection_report.json"}});

  const char* names[] = {"salsa", "all_candidates", "spectral_residual", "fine_grained"};
  std::vector<DetectionAccumulator> acc(4);
  const pipeline::FrameStep step(sc.detector, RigFor(world), sc.stereo);
  Progress progress("detect-eval: frame", loop.total_camera_frames());
  int frames = 0;
  Tick t;
  while (loop.Next(&t)) {
    ThrowIfInterrupted();
    world.SetRobotPose(t.truth_pose);
    faults.BeforeSensing(world, t);
    if (!t.camera) continue;
    const auto handed_on = faults.Camera(t, [&] { return world.RenderStereo(); });
    if (!handed_on) continue;  // camera_dropout
    const sim::StereoFrame& frame = *handed_on;
    // The run's own detector (the frame step's), then the same candidates
    // selected with other saliency maps.
    saliency::DetectionDebug debug;
    const saliency::DetectionResult ours = step.Detect(frame.left_bgr, &debug);
    const saliency::Candidates& cands = debug.candidates;
    ScoreDetection(acc[0], ours, frame);
    ScoreDetection(acc[1], KeepAll(ours), frame);
    ScoreDetection(
        acc[2],
        saliency::SelectCandidates(cands,
                                   saliency::OpenCvSaliencyMap(
                                       frame.left_bgr, saliency::SaliencySource::kSpectralResidual),
                                   sc.detector),
        frame);
    ScoreDetection(
        acc[3],
        saliency::SelectCandidates(
            cands,
            saliency::OpenCvSaliencyMap(frame.left_bgr, saliency::SaliencySource::kFineGrained),
            sc.detector),
        frame);
    ++frames;
    progress.Update(frames);
  }
  progress.Finish();

  const DetectionMetrics m = acc[0].Result();
  nlohmann::ordered_json per_object = nlohmann::ordered_json::object();
  for (const auto& [object, r] : m.per_object) {
    per_object[world.features()[object].body_name] = {{"frames_eligible", r.frames_eligible},
                                                      {"frames_detected", r.frames_detected},
                                                      {"recall", RoundToSignificant(r.recall, 6)}};
  }
  nlohmann::ordered_json metrics = Summary(m);
  metrics["frames_scored"] = m.frames;
  metrics["objects_eligible"] = m.objects_eligible;
  metrics["objects_detected"] = m.objects_detected;
  nlohmann::ordered_json funnel = {{"candidates", m.candidates},
                                   {"kept", m.candidates_kept},
                                   {"rejected", m.candidates_rejected},
                                   {"kept_true_features", m.kept_true_features},
                                   {"rejected_true_features", m.rejected_true_features}};
  nlohmann::ordered_json baselines = nlohmann::ordered_json::object();
  for (int i = 1; i < 4; ++i) baselines[names[i]] = Summary(acc[i].Result());
  out.WriteJson("detection_report.json", {{"scenario", sc.name},
                                          {"frames", frames},
                                          {"metrics", metrics},
                                          {"funnel", funnel},
                                          {"per_object", per_object},
                                          {"baselines", baselines},
                                          {"provenance", ProvenanceJson(sc, world.renderer())}});

  std::printf("detect-eval %s: %d frames\n\n%-18s %9s %9s %12s\n", sc.name.c_str(), frames,
              "method", "precision", "recall", "features/fr");
  for (int i = 0; i < 4; ++i) {
    const DetectionMetrics r = acc[i].Result();
    std::printf("%-18s %9s %9s %12s\n", names[i], Fmt(r.detection_precision).c_str(),
                Fmt(r.detection_recall).c_str(), Fmt(r.features_per_frame).c_str());
  }
  std::printf(
      "\nfunnel: %d candidates -> %d kept (%d true features); %d rejected (%d were true "
      "features)\n",
      m.candidates, m.candidates_kept, m.kept_true_features, m.candidates_rejected,
      m.rejected_true_features);
  std::printf("\n%-28s %8s %8s %7s\n", "object", "eligible", "detected", "recall");
  for (const auto& [object, r] : m.per_object) {
    std::printf("%-28s %8d %8d %7s\n", world.features()[object].body_name.c_str(),
                r.frames_eligible, r.frames_detected, Fmt(r.recall).c_str());
  }
  std::printf("\nwrote %s\n", (out.path() / "detection_report.json").c_str());
  return kExitPassed;
}

}  // namespace salsa::harness
