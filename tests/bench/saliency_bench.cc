// Speed of the salient-feature detector (paper §2–4), stage by stage, and the
// whole detector against SIFT detectAndCompute on the same 640×480 frame in the
// same run. Argument: cv::setNumThreads (1 or 2); with 2, DetectorOptions::parallel.
//
// Input: the image named by $SALSA_BENCH_FRAME if set, else
// assets/bench/frame_640x480.png when it exists, else the synthetic room of
// tests/core/saliency/synthetic_scene.h. The frame used is printed in the context.
//
// BM_DetectorVsSift alternates SIFT and the detector in each iteration and reports
//   overhead_ratio = (detector − SIFT) / SIFT       (everything the paper adds)
//   maps_ratio     = (HSV + uniformity + entropy + saliency) / SIFT   (the maps only)
// from wall-clock time, overhead_ratio_cpu the same from process CPU time (all
// threads; robust when other processes load the machine), plus each stage's mean
// wall-clock milliseconds (the detector's own StageTimings).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/saliency/candidates.h"
#include "core/saliency/contour_regions.h"
#include "core/saliency/entropy.h"
#include "core/saliency/feature_detector.h"
#include "core/saliency/hsv.h"
#include "core/saliency/keypoint_clusters.h"
#include "core/saliency/saliency_map.h"
#include "core/saliency/selection.h"
#include "core/saliency/uniformity.h"
#include "tests/core/saliency/synthetic_scene.h"

namespace {

using namespace salsa::saliency;
using Clock = std::chrono::steady_clock;

// Process CPU time (every thread), ms.
double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

const cv::Mat& Frame() {
  static const cv::Mat frame = [] {
    const char* env = std::getenv("SALSA_BENCH_FRAME");
    const std::filesystem::path p =
        env != nullptr ? std::filesystem::path(env)
                       : std::filesystem::path(SALSA_SOURCE_DIR "/assets/bench/frame_640x480.png");
    cv::Mat img;
    if (std::filesystem::exists(p)) img = cv::imread(p.string(), cv::IMREAD_COLOR);
    benchmark::AddCustomContext("frame", img.empty() ? "synthetic room 640x480" : p.string());
    if (img.empty()) img = testing::MakeSyntheticRoom({640, 480}).bgr;
    return img;
  }();
  return frame;
}

const cv::Mat& Grey() {
  static const cv::Mat grey = [] {
    cv::Mat g;
    cv::cvtColor(Frame(), g, cv::COLOR_BGR2GRAY);
    return g;
  }();
  return grey;
}

DetectorOptions Options(const benchmark::State& state) {
  cv::setNumThreads(static_cast<int>(state.range(0)));
  DetectorOptions o;
  o.parallel = state.range(0) > 1;
  return o;
}

cv::Ptr<cv::SIFT> MakeSift(const DetectorOptions& o) {
  return cv::SIFT::create(o.sift.nfeatures, o.sift.octave_layers, o.sift.contrast_threshold,
                          o.sift.edge_threshold, o.sift.sigma);
}

void BM_Sift(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  auto sift = MakeSift(o);
  std::vector<cv::KeyPoint> k;
  cv::Mat d;
  for (auto _ : state) {
    sift->detectAndCompute(Grey(), cv::noArray(), k, d);
    benchmark::DoNotOptimize(d.data);
  }
  state.counters["keypoints"] = static_cast<double>(k.size());
}

void BM_KeypointClusters(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  std::vector<cv::KeyPoint> k;
  cv::Mat d;
  MakeSift(o)->detectAndCompute(Grey(), cv::noArray(), k, d);
  for (auto _ : state) {
    const auto clusters =
        ClusterKeypoints(k, o.cluster_link_frac * Grey().cols, o.min_cluster_keypoints);
    benchmark::DoNotOptimize(ClusterRegionMask(k, clusters, o.hull_margin_px, Grey().size()).data);
  }
}

void BM_Contours(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  for (auto _ : state) benchmark::DoNotOptimize(FilledContours(Grey(), cv::Mat(), o).mask.data);
}

// The same on the colour image (DetectorOptions::canny_colour): compare with BM_Contours.
void BM_ContoursColour(benchmark::State& state) {
  DetectorOptions o = Options(state);
  o.canny_colour = true;
  for (auto _ : state) benchmark::DoNotOptimize(FilledContours(Grey(), Frame(), o).mask.data);
}

void BM_Candidates(benchmark::State& state) {  // SIFT + clusters + contours + components
  const DetectorOptions o = Options(state);
  for (auto _ : state) benchmark::DoNotOptimize(ComputeCandidates(Grey(), o).labels.data);
}

void BM_Hsv(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ToHsv(Frame(), o.min_saturation_for_hue, o.parallel).val.data);
  }
}

void BM_Uniformity(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  const Candidates c = ComputeCandidates(Grey(), o);
  const HsvImage hsv = ToHsv(Frame(), o.min_saturation_for_hue, o.parallel);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ComputeUniformity(hsv, c.feature_mask, o, false).combined.data);
  }
}

void BM_Entropy(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  const HsvImage hsv = ToHsv(Frame(), o.min_saturation_for_hue, o.parallel);
  for (auto _ : state) benchmark::DoNotOptimize(ComputeEntropy(hsv, o).combined.data);
}

void BM_SaliencyMap(benchmark::State& state) {  // HSV + uniformity + entropy + product
  const DetectorOptions o = Options(state);
  const Candidates c = ComputeCandidates(Grey(), o);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ComputeSaliencyMap(Frame(), c.feature_mask, o).data);
  }
}

void BM_Selection(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  const Candidates c = ComputeCandidates(Grey(), o);
  const cv::Mat s = ComputeSaliencyMap(Frame(), c.feature_mask, o);
  for (auto _ : state) benchmark::DoNotOptimize(SelectCandidates(c, s, o).num_selected);
  state.counters["candidates"] = static_cast<double>(c.regions.size());
}

void BM_Detector(benchmark::State& state) {
  const FeatureDetector detector(Options(state));
  int selected = 0;
  for (auto _ : state) selected = detector.Detect(Frame()).num_selected;
  state.counters["selected"] = selected;
}

void BM_DetectorVsSift(benchmark::State& state) {
  const DetectorOptions o = Options(state);
  const FeatureDetector detector(o);
  auto sift = MakeSift(o);
  std::vector<cv::KeyPoint> k;
  cv::Mat d;
  double sift_ms = 0.0, det_ms = 0.0, maps_ms = 0.0, sift_cpu = 0.0, det_cpu = 0.0;
  StageTimings sum;
  for (auto _ : state) {
    const double c0 = CpuMs();
    auto t0 = Clock::now();
    sift->detectAndCompute(Grey(), cv::noArray(), k, d);
    auto t1 = Clock::now();
    const double c1 = CpuMs();
    const DetectionResult r = detector.Detect(Frame());
    auto t2 = Clock::now();
    const double c2 = CpuMs();
    sift_cpu += c1 - c0;
    det_cpu += c2 - c1;
    sift_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    det_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    const StageTimings& t = r.timings;
    maps_ms += t.hsv_ms + t.uniformity_ms + t.entropy_ms + t.saliency_ms;
    sum.sift_ms += t.sift_ms;
    sum.clusters_ms += t.clusters_ms;
    sum.contours_ms += t.contours_ms;
    sum.components_ms += t.components_ms;
    sum.hsv_ms += t.hsv_ms;
    sum.uniformity_ms += t.uniformity_ms;
    sum.entropy_ms += t.entropy_ms;
    sum.saliency_ms += t.saliency_ms;
    sum.selection_ms += t.selection_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["sift_ms"] = sift_ms / n;
  state.counters["detector_ms"] = det_ms / n;
  state.counters["overhead_ratio"] = (det_ms - sift_ms) / sift_ms;
  state.counters["maps_ratio"] = maps_ms / sift_ms;
  state.counters["overhead_ratio_cpu"] = (det_cpu - sift_cpu) / sift_cpu;
  state.counters["st_sift_ms"] = sum.sift_ms / n;
  state.counters["st_clusters_ms"] = sum.clusters_ms / n;
  state.counters["st_contours_ms"] = sum.contours_ms / n;
  state.counters["st_components_ms"] = sum.components_ms / n;
  state.counters["st_hsv_ms"] = sum.hsv_ms / n;
  state.counters["st_uniformity_ms"] = sum.uniformity_ms / n;
  state.counters["st_entropy_ms"] = sum.entropy_ms / n;
  state.counters["st_saliency_ms"] = sum.saliency_ms / n;
  state.counters["st_selection_ms"] = sum.selection_ms / n;
}

#define SALSA_BENCH(fn) BENCHMARK(fn)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()
SALSA_BENCH(BM_Sift);
SALSA_BENCH(BM_KeypointClusters);
SALSA_BENCH(BM_Contours);
SALSA_BENCH(BM_ContoursColour);
SALSA_BENCH(BM_Candidates);
SALSA_BENCH(BM_Hsv);
SALSA_BENCH(BM_Uniformity);
SALSA_BENCH(BM_Entropy);
SALSA_BENCH(BM_SaliencyMap);
SALSA_BENCH(BM_Selection);
SALSA_BENCH(BM_Detector);
SALSA_BENCH(BM_DetectorVsSift)->MinTime(3.0);

}  // namespace

int main(int argc, char** argv) {
  Frame();  // load first, so the context names the frame
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
