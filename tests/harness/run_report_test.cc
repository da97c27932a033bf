// A run's Report: metrics only from the scores, timing from the wall clock, and
// thresholds checked against both (timing.real_time_factor under timing).
#include "harness/run_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/metrics/metric_names.h"

namespace salsa::harness {
namespace {

RunData Data(double wall_s) {
  RunData d;
  d.t_s = {0.0, 0.5, 1.0, 2.0};
  d.wall_s = wall_s;
  d.threads = 1;
  d.times.detect_ms = 12.5;
  return d;
}

Scenario WithThresholds(std::vector<Threshold> thresholds) {
  Scenario sc;
  sc.name = "unit";
  sc.seed = 3;
  sc.thresholds = std::move(thresholds);
  return sc;
}

TEST(BuildReport, KeepsTheWallClockOutOfTheMetrics) {
  RunScores scores;
  scores.metrics = {{"ate_rmse_m", 0.05}};
  const Report r = BuildReport(WithThresholds({}), Data(4.0), scores);
  EXPECT_EQ(r.metrics, scores.metrics);
  EXPECT_DOUBLE_EQ(r.timing.simulated_s, 2.0);
  EXPECT_DOUBLE_EQ(r.timing.real_time_factor, 0.5);
  EXPECT_DOUBLE_EQ(r.timing.stage_ms.at("detect"), 12.5);
  EXPECT_EQ(r.timing.threads, 1);
  EXPECT_TRUE(r.passed);
  EXPECT_TRUE(std::isnan(BuildReport(WithThresholds({}), Data(0.0), scores).timing.real_time_factor));
}

TEST(BuildReport, ChecksATimingThresholdAgainstTheTiming) {
  RunScores scores;
  scores.metrics = {{"ate_rmse_m", 0.05}};
  const Report r = BuildReport(
      WithThresholds({{"ate_rmse_m", std::nullopt, 0.1}, {"timing.real_time_factor", 1.0, std::nullopt}}), Data(4.0),
      scores);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].metric, "timing.real_time_factor");
  EXPECT_DOUBLE_EQ(r.failures[0].value, 0.5);
  EXPECT_FALSE(r.passed);
}

TEST(ThresholdValues, AreTheMetricsAndEveryTimingMetric) {
  Report r;
  r.metrics = {{"ate_rmse_m", 0.05}};
  r.timing.wall_s = 2.0;
  r.timing.real_time_factor = 1.5;
  const auto v = ThresholdValues(r);
  EXPECT_EQ(v.size(), r.metrics.size() + TimingMetrics().size());
  for (const auto& m : TimingMetrics()) EXPECT_TRUE(v.count(m.name)) << m.name << " has no timing value";
  EXPECT_DOUBLE_EQ(v.at("timing.real_time_factor"), 1.5);
  EXPECT_DOUBLE_EQ(v.at("ate_rmse_m"), 0.05);
}

}  // namespace
}  // namespace salsa::harness
