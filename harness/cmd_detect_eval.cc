// `salsa detect-eval SCENARIO`: renders the scenario's camera frames along its
// path and scores the detector against the truth masks, side by side with
// three baselines that share its candidates and selection rule:
//   all_candidates   every candidate kept (no saliency selection)
//   spectral_residual  OpenCV contrib's StaticSaliencySpectralResidual map
//   fine_grained       OpenCV contrib's StaticSaliencyFineGrained map
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <map>
#include <string>

#include "core/geometry/angles.h"
#include "core/pipeline/frame_step.h"
#include "core/saliency/candidates.h"
#include "core/saliency/saliency_map.h"
#include "core/saliency/selection.h"
#include "harness/apartment_images.h"
#include "harness/commands.h"
#include "harness/detection_scoring.h"
#include "harness/errors.h"
#include "harness/fault_injector.h"
#include "harness/interrupt.h"
#include "harness/io/number_format.h"
#include "harness/metrics/false_features.h"
#include "harness/metrics/grouped_recall.h"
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

// The features the stereo measurement turned into observations (stereo status
// kOk): what the filter receives of the detection. No candidates: the funnel
// is the detector's, scored once with it.
saliency::DetectionResult MeasuredOnly(const pipeline::FrameMeasurement& m) {
  saliency::DetectionResult kept;
  for (const auto& f : m.stereo.features)
    if (f.status == stereo::StereoStatus::kOk)
      kept.features.push_back(m.detection.features[f.feature_index]);
  return kept;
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

// The geom id under most of mask's pixels (-1: none, or an empty mask); ties to
// the lower id.
int MostCommonGeom(const cv::Mat& mask, const cv::Mat& geom_ids) {
  std::map<int, long> count;
  for (int r = 0; r < mask.rows; ++r) {
    const unsigned char* m = mask.ptr<unsigned char>(r);
    const int* g = geom_ids.ptr<int>(r);
    for (int c = 0; c < mask.cols; ++c)
      if (m[c] != 0) ++count[g[c]];
  }
  int best = -1;
  long most = 0;
  for (const auto& [geom, n] : count)
    if (n > most) best = geom, most = n;
  return best;
}

// A body name without its trailing "_<digits>": "sofa_0" -> "sofa", "wall_3" -> "wall".
std::string BodyKind(const std::string& name) {
  const std::size_t u = name.find_last_of('_');
  if (u == std::string::npos || u + 1 == name.size() ||
      name.find_first_not_of("0123456789", u + 1) != std::string::npos)
    return name;
  return name.substr(0, u);
}

// What a geom is, for the false-feature breakdown: its top-level body's kind
// ("sofa"), or for a worldbody geom its own name's ("floor"; "wall" for any
// name with "wall" in it, "room_1_wall_north").
std::string KindOfGeom(const sim::World& world, int geom) {
  if (geom < 0) return "nothing";
  const std::string body = world.GeomRootBodyName(geom);
  if (body != "world") return BodyKind(body);
  const std::string name = world.GeomName(geom);
  return name.find("wall") != std::string::npos ? "wall" : BodyKind(name);
}

// Recall pooled by what the objects show (a generated apartment's
// generate.json): by object kind, image kind and image tag. Appends the
// printed table to *table.
nlohmann::ordered_json RecallByImage(const DetectionMetrics& m, const sim::World& world,
                                     const std::map<std::string, ObjectImage>& images,
                                     std::string* table) {
  std::map<int, std::vector<std::string>> object_kind, image_kind, tag;
  for (const auto& [object, r] : m.per_object) {
    const auto it = images.find(world.features()[object].body_name);
    if (it == images.end()) continue;
    object_kind[object] = {it->second.object_kind};
    image_kind[object] = {it->second.image_kind};
    tag[object] = it->second.tags;  // empty for an object without an image: no tag group
  }
  nlohmann::ordered_json j = {{"source", "generate.json"}};
  struct Grouping {
    const char* key;    // the report's key
    const char* label;  // the printed table's
    const std::map<int, std::vector<std::string>>* groups;
  };
  const Grouping groupings[] = {{"by_object_kind", "object kind", &object_kind},
                                {"by_image_kind", "image kind", &image_kind},
                                {"by_image_tag", "image tag", &tag}};
  for (const auto& [key, label, groups] : groupings) {
    nlohmann::ordered_json g = nlohmann::ordered_json::object();
    for (const auto& [name, p] : PoolRecall(m.per_object, *groups)) {
      g[name] = {{"objects", p.objects},
                 {"frames_eligible", p.frames_eligible},
                 {"frames_detected", p.frames_detected},
                 {"recall", RoundToSignificant(p.recall, 6)}};
      *table += fmt::format("{:<28} {:>8} {:>8} {:>8} {:>7}\n", fmt::format("{} {}", label, name),
                            p.objects, p.frames_eligible, p.frames_detected, Fmt(p.recall));
    }
    j[key] = g;
  }
  return j;
}

}  // namespace

int RunDetectEval(const CommonArgs& args) {
  const Scenario sc = LoadScenario(args.scenario, args.overrides);
  // What the objects show, for recall by kind of image: a generated apartment's
  // generate.json beside its scene (read first: a broken one fails before the frames).
  const auto images = ReadObjectImages(sc.scene_path.parent_path() / "generate.json");
  sim::World world = LoadScoredWorld(sc);
  SensorLoop loop(sc);
  FaultInjector faults(sc);  // image faults and moved objects act here as in `run`
  const OutputDir out(args.out_dir.empty() ? DefaultOutDir(sc.file, "detect-eval") : args.out_dir,
                      {{sc.file, sc.scene_path}, {"detection_report.json", "false_features.csv"}});

  // acc[4]: the run's detector, only the features the stereo measurement kept.
  const char* names[] = {"salsa", "all_candidates", "spectral_residual", "fine_grained",
                         "salsa_measured"};
  std::vector<DetectionAccumulator> acc(5);
  const pipeline::FrameStep step(sc.detector, RigFor(world), sc.stereo);
  FalseFeatureCounts false_features;         // of the run's own detector
  std::map<std::string, int> false_by_kind;  // the same, by the kind of body under most of them
  std::map<std::string, int> measured_false_by_kind;  // those the stereo measurement kept
  // The stereo status of each detected feature: [0] true features, [1] false ones.
  std::map<std::string, int> stereo_status[2];
  // One row per false feature of the run's detector, to find the frames to look at.
  std::string false_rows =
      "frame,t_s,x_m,y_m,heading_deg,bbox_x,bbox_y,bbox_w,bbox_h,area_px,"
      "surface,body,stereo_status,s_in,s_out,ratio,keypoints\n";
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
    const pipeline::FrameMeasurement measured =
        step.MeasureNew(frame.left_bgr, frame.right_bgr, &debug);
    const saliency::DetectionResult& ours = measured.detection;
    ScoreDetection(acc[4], MeasuredOnly(measured), frame);
    const saliency::Candidates& cands = debug.candidates;
    const FrameDetection scored = ScoreDetection(acc[0], ours, frame);
    for (std::size_t i = 0; i < scored.features.size(); ++i) {
      const std::string status(stereo::ToString(measured.stereo.features[i].status));
      ++stereo_status[scored.features[i].true_positive ? 0 : 1][status];
      if (scored.features[i].true_positive) continue;
      const auto& f = ours.features[i];
      const cv::Mat mask = saliency::FullImageMask(f.mask, f.bbox, frame.object_ids.size());
      const FalseSurface surface = SurfaceUnder(mask, frame.object_ids);
      false_features.Add(surface);
      const std::string kind = KindOfGeom(world, MostCommonGeom(mask, frame.geom_ids));
      ++false_by_kind[kind];
      false_rows +=
          fmt::format("{},{},{:.4f},{:.4f},{:.3f},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                      t.camera_frame, FormatNumberExact(t.t_s), t.truth_pose.x_m, t.truth_pose.y_m,
                      geometry::RadToDeg(t.truth_pose.theta_rad), f.bbox.x, f.bbox.y, f.bbox.width,
                      f.bbox.height, cv::countNonZero(f.mask), ToString(surface), kind, status,
                      RoundToSignificant(f.s_in, 6), RoundToSignificant(f.s_out, 6),
                      RoundToSignificant(f.ratio, 6), f.keypoints.size());
      if (measured.stereo.features[i].status == stereo::StereoStatus::kOk)
        ++measured_false_by_kind[kind];
    }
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
  std::string image_table;
  std::optional<nlohmann::ordered_json> by_image;
  if (images) by_image = RecallByImage(m, world, *images, &image_table);
  nlohmann::ordered_json metrics = Summary(m);
  metrics["frames_scored"] = m.frames;
  metrics["objects_eligible"] = m.objects_eligible;
  metrics["objects_detected"] = m.objects_detected;
  nlohmann::ordered_json funnel = {{"candidates", m.candidates},
                                   {"kept", m.candidates_kept},
                                   {"rejected", m.candidates_rejected},
                                   {"kept_true_features", m.kept_true_features},
                                   {"rejected_true_features", m.rejected_true_features}};
  // What the false features lie on (metrics/false_features.h).
  const nlohmann::ordered_json false_on = {
      {ToString(FalseSurface::kPartObject), false_features.part_object},
      {ToString(FalseSurface::kWall), false_features.wall},
      {ToString(FalseSurface::kFloor), false_features.floor},
      {ToString(FalseSurface::kOther), false_features.other},
      {ToString(FalseSurface::kNothing), false_features.nothing}};
  nlohmann::ordered_json stereo_funnel = nlohmann::ordered_json::object();
  for (int k = 0; k < 2; ++k) {
    nlohmann::ordered_json counts = nlohmann::ordered_json::object();
    for (const auto& [status, n] : stereo_status[k]) counts[status] = n;
    stereo_funnel[k == 0 ? "true_features" : "false_features"] = counts;
  }
  nlohmann::ordered_json by_kind = nlohmann::ordered_json::object();
  for (const auto& [kind, n] : false_by_kind) by_kind[kind] = n;
  nlohmann::ordered_json measured_by_kind = nlohmann::ordered_json::object();
  for (const auto& [kind, n] : measured_false_by_kind) measured_by_kind[kind] = n;
  nlohmann::ordered_json baselines = nlohmann::ordered_json::object();
  for (int i = 1; i < 4; ++i) baselines[names[i]] = Summary(acc[i].Result());
  out.WriteText("false_features.csv", false_rows);
  nlohmann::ordered_json report = {{"scenario", sc.name},
                                   {"frames", frames},
                                   {"metrics", metrics},
                                   {"measured", Summary(acc[4].Result())},
                                   {"funnel", funnel},
                                   {"false_features_on", false_on},
                                   {"false_features_by_body", by_kind},
                                   {"measured_false_features_by_body", measured_by_kind},
                                   {"stereo_status", stereo_funnel},
                                   {"per_object", per_object},
                                   {"baselines", baselines},
                                   {"provenance", ProvenanceJson(sc, world.renderer())}};
  if (by_image) report["recall_by_image"] = *by_image;
  out.WriteJson("detection_report.json", report);

  std::printf("detect-eval %s: %d frames\n\n%-18s %9s %9s %12s\n", sc.name.c_str(), frames,
              "method", "precision", "recall", "features/fr");
  for (const int i : {0, 4, 1, 2, 3}) {
    const DetectionMetrics r = acc[i].Result();
    std::printf("%-18s %9s %9s %12s\n", names[i], Fmt(r.detection_precision).c_str(),
                Fmt(r.detection_recall).c_str(), Fmt(r.features_per_frame).c_str());
  }
  std::printf("(salsa_measured: the features the stereo measurement made observations of)\n");
  std::printf(
      "\nfunnel: %d candidates -> %d kept (%d true features); %d rejected (%d were true "
      "features)\n",
      m.candidates, m.candidates_kept, m.kept_true_features, m.candidates_rejected,
      m.rejected_true_features);
  std::printf(
      "false features on: %d part of an object (below the overlap rule), %d wall, %d floor, %d "
      "other geometry (furniture, frames), %d nothing\n",
      false_features.part_object, false_features.wall, false_features.floor, false_features.other,
      false_features.nothing);
  for (int k = 0; k < 2; ++k) {
    std::string counts;
    for (const auto& [status, n] : stereo_status[k]) counts += fmt::format(" {} {},", status, n);
    if (!counts.empty()) counts.pop_back();
    std::printf("stereo status of the %s features:%s\n", k == 0 ? "true" : "false",
                counts.empty() ? " none" : counts.c_str());
  }
  std::string kinds;
  for (const auto& [kind, n] : false_by_kind) kinds += fmt::format(" {} {},", kind, n);
  if (!kinds.empty()) kinds.pop_back();
  std::printf("false features by the body under most of them:%s\n",
              kinds.empty() ? " none" : kinds.c_str());
  kinds.clear();
  for (const auto& [kind, n] : measured_false_by_kind) kinds += fmt::format(" {} {},", kind, n);
  if (!kinds.empty()) kinds.pop_back();
  std::printf("of them, measured (observations the filter receives):%s\n",
              kinds.empty() ? " none" : kinds.c_str());
  std::printf("\n%-28s %8s %8s %7s\n", "object", "eligible", "detected", "recall");
  for (const auto& [object, r] : m.per_object) {
    std::printf("%-28s %8d %8d %7s\n", world.features()[object].body_name.c_str(),
                r.frames_eligible, r.frames_detected, Fmt(r.recall).c_str());
  }
  if (by_image) {
    std::printf("\nrecall by what the objects show (generate.json)\n%-28s %8s %8s %8s %7s\n%s",
                "group", "objects", "eligible", "detected", "recall", image_table.c_str());
  }
  std::printf("\nwrote %s and false_features.csv (one row per false feature)\n",
              (out.path() / "detection_report.json").c_str());
  return kExitPassed;
}

}  // namespace salsa::harness
