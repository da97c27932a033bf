#include "harness/metrics/metric_names.h"

#include <gtest/gtest.h>

#include <set>

namespace salsa::harness {
namespace {

TEST(MetricNames, AreUniqueAndCarryTheDesignNames) {
  const auto& names = KnownMetricNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const char* n : {"final_position_error_m", "ate_rmse_m", "landmark_rmse_m", "loop_closures",
                        "detection_precision", "map_occupied_recall", "nees_pose_mean",
                        "map_doubled_wall", "real_time_factor"}) {
    EXPECT_TRUE(IsKnownMetric(n)) << n;
  }
  EXPECT_FALSE(IsKnownMetric("ate_rmse"));
}

TEST(MetricNames, TimingMetricsAreKnownMetrics) {
  for (const auto& n : TimingMetricNames()) EXPECT_TRUE(IsKnownMetric(n)) << n;
  EXPECT_TRUE(IsTimingMetric("real_time_factor"));
  EXPECT_FALSE(IsTimingMetric("ate_rmse_m"));
}

}  // namespace
}  // namespace salsa::harness
