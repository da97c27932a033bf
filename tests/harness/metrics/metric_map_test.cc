#include "harness/metrics/metric_map.h"

#include "harness/metrics/fault_metrics.h"

#include <gtest/gtest.h>

#include "harness/metrics/metric_names.h"

namespace salsa::harness {
namespace {

TEST(MetricMap, EveryNameItWritesIsAKnownMetric) {
  MetricMap m;
  AddMetrics(TrajectoryMetrics{}, "", &m);
  AddMetrics(TrajectoryMetrics{}, "odometry_", &m);
  AddMetrics(TrajectoryMetrics{}, "smoothed_", &m);
  AddMetrics(ConsistencyMetrics{}, &m);
  AddMetrics(LandmarkMetrics{}, &m);
  AddMetrics(AssociationMetrics{}, &m);
  AddMetrics(DetectionMetrics{}, &m);
  AddMetrics(StereoMetrics{}, &m);
  for (const char* prefix : {"map_", "smoothed_map_", "odometry_map_"}) {
    AddMetrics(OccupancyMetrics{}, prefix, &m);
    AddMetrics(DoubledWallMetrics{}, prefix, &m);
  }
  AddMetrics(FaultCounts{}, &m);
  AddMetrics(MovedObjectMetrics{}, &m);
  EXPECT_EQ(m.size(), 64u);
  for (const auto& [name, v] : m) EXPECT_TRUE(IsKnownMetric(name)) << name;
  // What is known but not written here comes from elsewhere in the runner.
  for (const auto& name : KnownMetricNames()) {
    if (!m.count(name)) {
      EXPECT_TRUE(name == "loop_closures" || name == "estimated_scale_error" ||
                  name == "estimated_heading_drift_rad_per_m" || name == "wrong_loop_closures" ||
                  name == "twin_confusions" || name == "nees_pose_first_spike_s" ||
                  name == "repeated_frames_skipped" || name == "outage_pose_sigma_growth_m" ||
                  name == "odometry_final_error_ratio")
          << name;
    }
  }
}

TEST(MetricMap, CarriesTheValues) {
  MetricMap m;
  TrajectoryMetrics t;
  t.ate_rmse_m = 0.25;
  AddMetrics(t, "odometry_", &m);
  LandmarkMetrics l;
  l.landmarks_mapped = 7;
  AddMetrics(l, &m);
  EXPECT_DOUBLE_EQ(m.at("odometry_ate_rmse_m"), 0.25);
  EXPECT_DOUBLE_EQ(m.at("landmarks_mapped"), 7.0);
}

}  // namespace
}  // namespace salsa::harness
