// StereoMeasurer::Measure for ~10 features x ~30 keypoints against ~1000 right
// keypoints (synthetic), the same with a region per feature under each
// FeaturePoint mode, and SIFT on a 640 x 480 right image.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/stereo/right_features.h"
#include "core/stereo/stereo_measurer.h"
#include "core/stereo/triangulation.h"
#include "sim/random.h"

namespace {

using namespace salsa::stereo;

cv::Mat RandomDescriptor(salsa::sim::GaussianStream& rng) {
  cv::Mat d(1, 128, CV_32F);
  for (int i = 0; i < 128; ++i) d.at<float>(i) = static_cast<float>(std::abs(rng.Standard()));
  return d * (512.0 / cv::norm(d));
}

struct Scene {
  std::vector<FeatureKeypoints> features;
  RightFeatures right;
};

// `num_features` posters of `per_feature` keypoints at 1.5-6 m, each with its
// right partner, plus clutter up to `num_right` right keypoints.
Scene MakeScene(const StereoRig& rig, int num_features, int per_feature, int num_right) {
  salsa::sim::GaussianStream rng(42);
  Scene s;
  for (int f = 0; f < num_features; ++f) {
    FeatureKeypoints fk;
    fk.feature_index = f;
    const double Z = 1.5 + 4.5 * rng.Uniform01();
    const Eigen::Vector3d c(Z * (rng.Uniform01() - 0.5), 0.3 * (rng.Uniform01() - 0.5), Z);
    for (int k = 0; k < per_feature; ++k) {
      const Eigen::Vector3d p =
          c + Eigen::Vector3d(0.4 * (rng.Uniform01() - 0.5), 0.4 * (rng.Uniform01() - 0.5), 0.0);
      const Eigen::Vector3d uvd = ProjectToUvd(rig, p);
      const cv::Mat desc = RandomDescriptor(rng);
      fk.keypoints.emplace_back(static_cast<float>(uvd.x()), static_cast<float>(uvd.y()), 4.0f);
      fk.descriptors.push_back(desc);
      s.right.keypoints.emplace_back(static_cast<float>(uvd.x() - uvd.z() + 0.3 * rng.Standard()),
                                     static_cast<float>(uvd.y() + 0.3 * rng.Standard()), 4.0f);
      s.right.descriptors.push_back(cv::Mat(desc + 2.0f));
    }
    s.features.push_back(std::move(fk));
  }
  while (static_cast<int>(s.right.keypoints.size()) < num_right) {
    s.right.keypoints.emplace_back(static_cast<float>(640 * rng.Uniform01()),
                                   static_cast<float>(480 * rng.Uniform01()), 4.0f);
    s.right.descriptors.push_back(RandomDescriptor(rng));
  }
  return s;
}

// The timed loop: Measure on the scene, the count of measured features as a counter.
void RunMeasure(benchmark::State& state, const StereoMeasurer& measurer, const Scene& scene) {
  int ok = 0;
  for (auto _ : state) {
    const StereoResult r = measurer.Measure(scene.features, scene.right);
    ok = r.num_ok();
    benchmark::DoNotOptimize(r);
  }
  state.counters["features_ok"] = ok;
}

void BM_Measure(benchmark::State& state) {
  const StereoRig rig;
  const Scene scene = MakeScene(rig, static_cast<int>(state.range(0)),
                                static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  RunMeasure(state, StereoMeasurer(rig, StereoOptions{}), scene);
}
BENCHMARK(BM_Measure)
    ->Args({10, 30, 1000})
    ->Args({10, 30, 3000})
    ->Args({30, 30, 1000})
    ->Unit(benchmark::kMicrosecond);

// The same 10 posters, each with a 160 x 120 px region (a full mask), measured
// with each FeaturePoint mode: the cost of the region's point over the matching.
void BM_MeasureFeaturePoint(benchmark::State& state) {
  const StereoRig rig;
  Scene scene = MakeScene(rig, 10, 30, 1000);
  for (FeatureKeypoints& f : scene.features) {
    cv::Point2f c(0, 0);
    for (const cv::KeyPoint& k : f.keypoints) c += k.pt / static_cast<float>(f.keypoints.size());
    f.image_size = cv::Size(640, 480);
    f.bbox = cv::Rect(static_cast<int>(c.x) - 80, static_cast<int>(c.y) - 60, 160, 120) &
             cv::Rect(30, 30, 580, 420);
    f.mask = cv::Mat(f.bbox.size(), CV_8U, cv::Scalar(255));
  }
  StereoOptions o;
  o.feature_point = static_cast<FeaturePoint>(state.range(0));
  o.border_margin_px = -1;
  RunMeasure(state, StereoMeasurer(rig, o), scene);
  state.SetLabel(o.feature_point == FeaturePoint::kMatchedKeypoints    ? "matched_keypoints"
                 : o.feature_point == FeaturePoint::kRegionCentroid    ? "region_centroid"
                 : o.feature_point == FeaturePoint::kRegionRayCentroid ? "region_ray_centroid"
                                                                       : "region_plane_centroid");
}
BENCHMARK(BM_MeasureFeaturePoint)
    ->Arg(static_cast<int>(FeaturePoint::kMatchedKeypoints))
    ->Arg(static_cast<int>(FeaturePoint::kRegionCentroid))
    ->Arg(static_cast<int>(FeaturePoint::kRegionRayCentroid))
    ->Arg(static_cast<int>(FeaturePoint::kRegionPlaneCentroid))
    ->Unit(benchmark::kMicrosecond);

void BM_ComputeRightFeatures_640x480(benchmark::State& state) {
  salsa::sim::GaussianStream rng(1);
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(128));
  for (int i = 0; i < 400; ++i) {
    const cv::Point c(static_cast<int>(640 * rng.Uniform01()),
                      static_cast<int>(480 * rng.Uniform01()));
    cv::circle(img, c, 3 + static_cast<int>(12 * rng.Uniform01()),
               cv::Scalar(255 * rng.Uniform01()), cv::FILLED, cv::LINE_AA);
  }
  size_t n = 0;
  for (auto _ : state) n = ComputeRightFeatures(img).keypoints.size();
  state.counters["keypoints"] = static_cast<double>(n);
}
BENCHMARK(BM_ComputeRightFeatures_640x480)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
