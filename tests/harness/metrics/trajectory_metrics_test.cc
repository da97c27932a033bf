#include "harness/metrics/trajectory_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/geometry/angles.h"

namespace salsa::harness {
namespace {

using geometry::kPi;

// A square-ish loop sampled every 0.1 m: 4 m by 2 m.
std::vector<Pose2> Loop() {
  std::vector<Pose2> p;
  const double step = 0.1;
  for (int i = 0; i < 40; ++i) p.push_back({i * step, 0.0, 0.0});
  for (int i = 0; i < 20; ++i) p.push_back({4.0, i * step, kPi / 2});
  for (int i = 0; i < 40; ++i) p.push_back({4.0 - i * step, 2.0, kPi});
  for (int i = 0; i < 20; ++i) p.push_back({0.0, 2.0 - i * step, -kPi / 2});
  return p;
}

std::vector<Pose2> Apply(const Pose2& t, const std::vector<Pose2>& path) {
  std::vector<Pose2> out;
  for (const auto& p : path) out.push_back(t.Compose(p));
  return out;
}

TEST(TravelledDistance, AccumulatesStepLengths) {
  const auto d = TravelledDistance({{0, 0, 0}, {3, 4, 0}, {3, 5, 1}});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d[0], 0.0);
  EXPECT_DOUBLE_EQ(d[1], 5.0);
  EXPECT_DOUBLE_EQ(d[2], 6.0);
}

TEST(TrajectoryMetrics, PerfectEstimateScoresZero) {
  const auto truth = Loop();
  const TrajectoryMetrics m = ComputeTrajectoryMetrics(truth, truth);
  EXPECT_DOUBLE_EQ(m.ate_rmse_m, 0.0);
  EXPECT_NEAR(m.ate_aligned_rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(m.rpe_trans_per_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.final_position_error_m, 0.0);
  EXPECT_DOUBLE_EQ(m.final_heading_error_deg, 0.0);
  EXPECT_DOUBLE_EQ(m.max_position_error_m, 0.0);
  EXPECT_EQ(m.series.size(), truth.size());
}

TEST(TrajectoryMetrics, ConstantOffsetIsAteButNotAlignedAteNorRpe) {
  const auto truth = Loop();
  std::vector<Pose2> est;
  for (const auto& p : truth) est.push_back({p.x_m + 0.3, p.y_m - 0.4, p.theta_rad});
  const TrajectoryMetrics m = ComputeTrajectoryMetrics(truth, est);
  EXPECT_NEAR(m.ate_rmse_m, 0.5, 1e-12);
  EXPECT_NEAR(m.ate_aligned_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(m.rpe_trans_per_m, 0.0, 1e-12);
  EXPECT_NEAR(m.final_position_error_m, 0.5, 1e-12);
  EXPECT_NEAR(m.max_position_error_m, 0.5, 1e-12);
}

TEST(AlignSe2, RecoversARigidTransformOfThePath) {
  const auto truth = Loop();
  const Pose2 t{1.5, -0.7, 0.8};
  const auto est = Apply(t, truth);
  const Pose2 a = AlignSe2(truth, est);  // maps est back onto truth: a = t^-1
  const Pose2 id = a.Compose(t);
  EXPECT_NEAR(id.x_m, 0.0, 1e-9);
  EXPECT_NEAR(id.y_m, 0.0, 1e-9);
  EXPECT_NEAR(id.theta_rad, 0.0, 1e-9);
  EXPECT_NEAR(AteAlignedRmse(truth, est), 0.0, 1e-9);
  EXPECT_GT(AteRmse(truth, est), 1.0);
}

TEST(AlignSe2, AlignedErrorIsNeverAboveUnalignedError) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 0.05);
  const auto truth = Loop();
  std::vector<Pose2> est;
  for (const auto& p : truth) est.push_back({p.x_m + n(rng) + 0.1, p.y_m + n(rng), p.theta_rad});
  EXPECT_LE(AteAlignedRmse(truth, est), AteRmse(truth, est));
  EXPECT_GT(AteAlignedRmse(truth, est), 0.0);
}

TEST(RpeTransPerMetre, ScaleErrorGivesItsFraction) {
  // The estimate travels 2 % farther than the truth along a straight line.
  std::vector<Pose2> truth, est;
  for (int i = 0; i <= 100; ++i) {
    truth.push_back({0.05 * i, 0.0, 0.0});
    est.push_back({0.05 * 1.02 * i, 0.0, 0.0});
  }
  EXPECT_NEAR(RpeTransPerMetre(truth, est, 1.0), 0.02, 1e-9);
  EXPECT_NEAR(RpeTransPerMetre(truth, est, 2.0), 0.02, 1e-9);
}

TEST(RpeTransPerMetre, ARotatedButSelfConsistentPathHasNoRpeAWrongHeadingHas) {
  // `est` is the whole path rotated by a: every relative motion is right.
  const double a = 0.01;
  std::vector<Pose2> truth, est;
  for (int i = 0; i <= 50; ++i) {
    truth.push_back({0.1 * i, 0.0, 0.0});
    est.push_back({0.1 * i * std::cos(a), 0.1 * i * std::sin(a), a});
  }
  EXPECT_NEAR(RpeTransPerMetre(truth, est, 1.0), 0.0, 1e-9);  // consistent in its own frame
  std::vector<Pose2> bent = truth;                            // heading wrong, path right
  for (auto& p : bent) p.theta_rad = a;
  // Relative motion in the estimate's frame points a off the true direction.
  EXPECT_NEAR(RpeTransPerMetre(truth, bent, 1.0), 2.0 * std::sin(a / 2.0), 1e-9);
}

// Steps of exactly 8 mm make 1 m windows of 125 steps; rounding the positions
// by a few ulps either way must not move a window's end by a step.
TEST(RpeTransPerMetre, AWindowEndIsNotDecidedByTheLastBitsOfTheDistance) {
  std::vector<Pose2> truth, jittered, est;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> ulps(-4, 4);
  for (int i = 0; i <= 400; ++i) {
    const double x = 0.008 * i;
    truth.push_back({x, 0.0, 0.0});
    double xj = x;
    for (int k = ulps(rng); k != 0; k += (k > 0 ? -1 : 1))
      xj = std::nextafter(xj, k > 0 ? 1e9 : -1e9);
    jittered.push_back({xj, 0.0, 0.0});
    est.push_back({x, 0.001 * std::sin(0.37 * i), 0.0});  // a wobble: each window's error differs
  }
  EXPECT_NEAR(RpeTransPerMetre(truth, est, 1.0), RpeTransPerMetre(jittered, est, 1.0), 1e-12);
}

TEST(RpeTransPerMetre, IsNaNWhenThePathIsShorterThanTheWindow) {
  const std::vector<Pose2> truth = {{0, 0, 0}, {0.5, 0, 0}};
  EXPECT_TRUE(std::isnan(RpeTransPerMetre(truth, truth, 1.0)));
}

TEST(TrajectoryMetrics, FinalHeadingErrorWrapsAcrossPi) {
  const std::vector<Pose2> truth = {{0, 0, 0}, {1, 0, kPi - 0.01}};
  const std::vector<Pose2> est = {{0, 0, 0}, {1, 0, -kPi + 0.01}};
  const TrajectoryMetrics m = ComputeTrajectoryMetrics(truth, est);
  EXPECT_NEAR(m.final_heading_error_deg, geometry::RadToDeg(0.02), 1e-9);
  EXPECT_NEAR(m.series.back().heading_error_deg, geometry::RadToDeg(0.02), 1e-9);
  EXPECT_DOUBLE_EQ(m.series.back().distance_m, 1.0);
}

TEST(TrajectoryMetrics, MaxErrorAndSeriesFollowTheWorstSample) {
  const std::vector<Pose2> truth = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<Pose2> est = {{0, 0, 0}, {1, 0.7, 0}, {2, 0.1, 0}};
  const TrajectoryMetrics m = ComputeTrajectoryMetrics(truth, est);
  EXPECT_NEAR(m.max_position_error_m, 0.7, 1e-12);
  EXPECT_NEAR(m.final_position_error_m, 0.1, 1e-12);
  EXPECT_NEAR(m.series[1].position_error_m, 0.7, 1e-12);
  EXPECT_NEAR(m.ate_rmse_m, std::sqrt((0.49 + 0.01) / 3.0), 1e-12);
}

TEST(TrajectoryMetrics, EmptyPathIsNaN) {
  const TrajectoryMetrics m = ComputeTrajectoryMetrics({}, {});
  EXPECT_TRUE(std::isnan(m.ate_rmse_m));
  EXPECT_TRUE(std::isnan(m.final_position_error_m));
  EXPECT_TRUE(m.series.empty());
}

TEST(TrajectoryMetricsOptions, DefaultsAreValidAndAZeroWindowIsNot) {
  EXPECT_FALSE(TrajectoryMetricsOptions{}.Validate());
  const auto err = TrajectoryMetricsOptions{.rpe_window_m = 0.0}.Validate();
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("rpe_window_m"), std::string::npos);
}

}  // namespace
}  // namespace salsa::harness
