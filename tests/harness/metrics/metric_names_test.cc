#include "harness/metrics/metric_names.h"

#include <gtest/gtest.h>

#include <set>

namespace salsa::harness {
namespace {

TEST(MetricNames, AreUniqueAndCarryTheDesignNames) {
  const auto& names = KnownMetricNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const char* n :
       {"final_position_error_m", "ate_rmse_m", "landmark_rmse_m", "loop_closures",
        "detection_precision", "map_occupied_recall", "nees_pose_mean", "map_doubled_wall"}) {
    EXPECT_TRUE(IsKnownMetric(n)) << n;
  }
  EXPECT_FALSE(IsKnownMetric("ate_rmse"));
  // Metrics are a pure function of (scenario, seed): the wall clock's values are not among them.
  EXPECT_FALSE(IsKnownMetric("real_time_factor"));
  EXPECT_FALSE(IsKnownMetric("timing.real_time_factor"));
}

TEST(MetricNames, EveryMetricSaysWhatItMeansOnOneLine) {
  ASSERT_EQ(KnownMetrics().size(), KnownMetricNames().size());
  for (const auto& m : KnownMetrics()) {
    EXPECT_GE(m.meaning.size(), 10u) << m.name;
    EXPECT_EQ(m.meaning.find('\n'), std::string::npos) << m.name;
    EXPECT_LE(m.name.size() + m.meaning.size(), 120u) << m.name << ": too long for one help line";
  }
}

TEST(MetricNames, TimingMetricsAreNotMetricsAndAnswerToTheirBareKeyToo) {
  ASSERT_FALSE(TimingMetrics().empty());
  for (const auto& m : TimingMetrics()) {
    EXPECT_FALSE(IsKnownMetric(m.name)) << m.name;
    EXPECT_TRUE(m.name.starts_with(kTimingMetricPrefix)) << m.name;
    EXPECT_TRUE(IsTimingMetric(m.name)) << m.name;
    EXPECT_EQ(ThresholdMetricName(m.name), m.name);
  }
  EXPECT_TRUE(IsTimingMetric("timing.real_time_factor"));
  EXPECT_TRUE(IsTimingMetric("real_time_factor"));
  EXPECT_FALSE(IsTimingMetric("ate_rmse_m"));
  EXPECT_FALSE(IsTimingMetric("timing.ate_rmse_m"));
  EXPECT_EQ(ThresholdMetricName("real_time_factor"), "timing.real_time_factor");
  EXPECT_EQ(ThresholdMetricName("ate_rmse_m"), "ate_rmse_m");
  EXPECT_TRUE(MetricHigherIsBetter("timing.real_time_factor"));  // faster
  EXPECT_FALSE(MetricHigherIsBetter("ate_rmse_m"));
}

}  // namespace
}  // namespace salsa::harness
