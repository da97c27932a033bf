// EKF-SLAM cost against the number of landmarks: an update is O(n^2) (the Joseph
// covariance update touches all of P), a prediction O(n) (only the pose rows and
// columns); the map-conditioned smoother history costs O(n^3) at the first
// prediction after an update and O(n) otherwise.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/slam/ekf_slam.h"
#include "core/slam/ekf_state.h"
#include "core/slam/observation_model.h"

namespace {

using salsa::geometry::Pose2;
using namespace salsa::slam;

const Eigen::Matrix2d kR = Eigen::Vector2d(0.0025, 3e-4).asDiagonal();

// A state with `n` landmarks on a ring around the robot, correlated through motion;
// with the odometry bias states when `bias`.
EkfState MakeState(int n, bool bias = false) {
  EkfOptions o;
  o.estimate_odometry_bias = bias;
  EkfState s = EkfState::ForOptions(Pose2{}, Eigen::Matrix3d::Identity() * 1e-4, o);
  for (int i = 0; i < n; ++i) {
    s.AddLandmark({3.0 + 0.5 * std::sin(i), -3.1 + 6.2 * i / n}, kR);
    if (i % 5 == 0) s.Predict({0.01, 0.05, 0.0}, o);
  }
  return s;
}

void BM_EkfUpdate(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  EkfState s = MakeState(n);
  const Eigen::Vector2d z = PredictObservation(s.pose(), s.landmark(n / 2));
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.Update(n / 2, z, kR));
  }
  st.SetComplexityN(n);
}
BENCHMARK(BM_EkfUpdate)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Complexity(benchmark::oNSquared);

void BM_EkfPredict(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  EkfState s = MakeState(n);
  const EkfOptions o;
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.Predict({0.001, 0.01, -0.001}, o));
  }
  st.SetComplexityN(n);
}
BENCHMARK(BM_EkfPredict)->Arg(10)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Complexity(benchmark::oN);

// The same with the 5-state robot block (pose + odometry scale and heading bias).
void BM_EkfPredictWithBias(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  EkfState s = MakeState(n, true);
  EkfOptions o;
  o.estimate_odometry_bias = true;
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.Predict({0.001, 0.01, -0.001}, o));
  }
  st.SetComplexityN(n);
}
BENCHMARK(BM_EkfPredictWithBias)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Complexity(benchmark::oN);

// One frame through EkfSlam: association (gating every landmark, descriptor matching
// the gated ones) plus the update, one observation with 12 descriptor rows.
void BM_SlamUpdateOneObservation(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  SlamOptions options;
  options.min_descriptor_matches = 0;  // random descriptors: gate on position only
  EkfSlam slam(options, Pose2{});
  cv::Mat desc(12, 128, CV_32F);
  cv::randu(desc, 0.0f, 1.0f);
  std::vector<std::string> keys;
  std::vector<salsa::stereo::Observation> obs;
  for (int i = 0; i < n; ++i) {
    salsa::stereo::Observation o;
    o.range_m = 3.0 + 0.5 * std::sin(i);
    o.bearing_rad = -3.1 + 6.2 * i / n;
    o.covariance = kR;
    o.descriptors = desc;
    obs.push_back(o);
    keys.push_back(std::to_string(i));
  }
  slam.UpdateWithKnownAssociation(obs, keys);
  const std::vector<salsa::stereo::Observation> one{obs[n / 2]};
  for (auto _ : st) {
    benchmark::DoNotOptimize(slam.Update(one));
  }
  st.SetComplexityN(n);
}
BENCHMARK(BM_SlamUpdateOneObservation)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Complexity(benchmark::oNSquared);

EkfSlam MakeSlam(int n, SmootherHistory mode) {
  SlamOptions options;
  options.smoother_history = mode;
  EkfSlam slam(options, Pose2{});
  std::vector<salsa::stereo::Observation> obs;
  std::vector<std::string> keys;
  for (int i = 0; i < n; ++i) {
    salsa::stereo::Observation o;
    o.range_m = 3.0;
    o.bearing_rad = -3.1 + 6.2 * i / n;
    o.covariance = kR;
    obs.push_back(o);
    keys.push_back(std::to_string(i));
  }
  slam.UpdateWithKnownAssociation(obs, keys);
  return slam;
}

// Predictions with no update in between (odometry ticks between camera frames).
template <SmootherHistory kMode>
void BM_SlamPredict(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  EkfSlam slam = MakeSlam(n, kMode);
  slam.Predict({0.0, 0.1, 0.0});
  for (auto _ : st) slam.Predict({0.001, 0.01, -0.001});
  st.SetComplexityN(n);
}
// Fixed iteration counts: every Predict appends a smoother history node.
BENCHMARK(BM_SlamPredict<SmootherHistory::kPoseMarginal>)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Iterations(20000)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_SlamPredict<SmootherHistory::kMapConditioned>)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Iterations(2000)
    ->Complexity(benchmark::oN);

// The first Predict after an update: the map-conditioned history solves with P_mm.
// Timed: one Update with one known observation plus one Predict.
template <SmootherHistory kMode>
void BM_SlamUpdateThenPredict(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  EkfSlam slam = MakeSlam(n, kMode);
  salsa::stereo::Observation o;
  o.range_m = 3.0;
  o.bearing_rad = -3.1;
  o.covariance = kR;
  const std::vector<salsa::stereo::Observation> one{o};
  const std::vector<std::string> key{"0"};
  for (auto _ : st) {
    slam.UpdateWithKnownAssociation(one, key);
    slam.Predict({0.0, 0.0, 0.0});
  }
  st.SetComplexityN(n);
}
BENCHMARK(BM_SlamUpdateThenPredict<SmootherHistory::kPoseMarginal>)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Iterations(500)
    ->Complexity(benchmark::oNSquared);
BENCHMARK(BM_SlamUpdateThenPredict<SmootherHistory::kMapConditioned>)
    ->Arg(10)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Iterations(500)
    ->Complexity(benchmark::oNCubed);

}  // namespace

BENCHMARK_MAIN();
