#include "harness/metrics/fault_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "harness/metrics/association_metrics.h"

namespace salsa::harness {
namespace {

TEST(OutageSigmaGrowth, TheGrowthOverTheWorstOutage) {
  std::vector<double> t;
  std::vector<Eigen::Matrix3d> cov;
  for (int i = 0; i < 10; ++i) {
    t.push_back(i);
    const double sigma = i < 3 ? 0.01 : 0.01 + 0.02 * (i - 2);  // grows from t = 3 on
    Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
    p(0, 0) = sigma * sigma;
    p(1, 1) = 1e-6;
    p(2, 2) = 1e-4;
    cov.push_back(p);
  }
  // [3, 6): sigma 0.01 at t = 2, 0.07 at t = 5; [7, 9): 0.09 at t = 6, 0.13 at t = 8.
  EXPECT_NEAR(OutageSigmaGrowth(t, cov, {{3, 6}}), 0.06, 1e-12);
  EXPECT_NEAR(OutageSigmaGrowth(t, cov, {{7, 9}, {3, 6}}), 0.06, 1e-12);
  EXPECT_NEAR(OutageSigmaGrowth(t, cov, {{7, 9}}), 0.04, 1e-12);
  EXPECT_NEAR(OutageSigmaGrowth(t, cov, {{0, 1}}), 0.01, 1e-12);  // from zero before the run
  EXPECT_TRUE(std::isnan(OutageSigmaGrowth(t, cov, {})));
  EXPECT_TRUE(std::isnan(OutageSigmaGrowth(t, cov, {{20, 30}})));
}

TEST(MovedObjectMetrics, CountsObservationsAfterTheMoveAndStaleAssociations) {
  const std::vector<ObjectMove> moves = {{"feature_a", 12.0, 10}};
  const std::map<int, int> first_frame = {{0, 2}, {1, 11}};
  const std::vector<ObservationOfObject> obs = {
      {5, "feature_a", true, 0},    // before the move: not counted
      {10, "feature_a", true, 0},   // after, onto the old landmark: stale
      {11, "feature_a", false, 1},  // started a new landmark
      {12, "feature_a", true, 1},   // onto the new one
      {12, "feature_b", true, 0},   // another object
      {13, "feature_a", false, -1},
  };
  const MovedObjectMetrics m = ComputeMovedObjectMetrics(obs, first_frame, moves);
  EXPECT_EQ(m.observations, 4);
  EXPECT_EQ(m.stale_associations, 1);
  EXPECT_EQ(ComputeMovedObjectMetrics(obs, first_frame, {}).observations, 0);
}

TEST(TwinConfusions, CountsObservationsOfOneTwinOnTheOthersLandmark) {
  const std::map<int, std::string> labels = {
      {0, "feature_travel"}, {1, "feature_travel_twin"}, {2, "feature_map"}};
  const std::vector<LabelledObservation> obs = {
      {0, "feature_travel"},   {1, "feature_travel_twin"},      {0, "feature_travel_twin"},
      {1, "feature_travel"},   {2, "feature_travel"},           {-1, "feature_travel_twin"},
      {2, "feature_map_twin"}, {0, "feature_travel_twin_twin"},
  };
  // Two confusions between the travel twins, one between feature_map and its twin;
  // a plain association error (travel on map) and an unassociated one are not.
  EXPECT_EQ(TwinConfusions(obs, labels), 3);
}

TEST(FaultCounts, EveryCountIsAMetric) {
  FaultCounts c;
  c.frames_dropped = 1;
  c.motion.slip_ticks = 7;
  std::map<std::string, double> m;
  AddMetrics(c, &m);
  EXPECT_EQ(m.size(), 11u);
  EXPECT_EQ(m.at("fault_frames_dropped"), 1);
  EXPECT_EQ(m.at("fault_slip_ticks"), 7);
}

}  // namespace
}  // namespace salsa::harness
