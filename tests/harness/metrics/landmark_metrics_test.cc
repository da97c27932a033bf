#include "harness/metrics/landmark_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace salsa::harness {
namespace {

TEST(MajorityLabels, TakesTheMostFrequentObjectPerLandmark) {
  const auto labels = MajorityLabels({{0, "poster_a"},
                                      {0, "poster_a"},
                                      {0, "fridge"},
                                      {1, "none"},
                                      {1, "none"},
                                      {1, "books"},
                                      {-1, "poster_a"}});
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels.at(0), "poster_a");
  EXPECT_EQ(labels.at(1), "none");
}

TEST(MajorityLabels, BreaksTiesForAnObjectThenAlphabetically) {
  const auto labels =
      MajorityLabels({{3, "none"}, {3, "zebra"}, {4, "poster_b"}, {4, "poster_a"}, {4, "none"}});
  EXPECT_EQ(labels.at(3), "zebra");
  EXPECT_EQ(labels.at(4), "poster_a");
}

TEST(LandmarkMetrics, CountsDuplicatesFalseLandmarksAndUniqueObjects) {
  const std::map<std::string, Eigen::Vector2d> objects = {
      {"poster_a", {1.0, 0.0}}, {"fridge", {0.0, 2.0}}, {"books", {5.0, 5.0}}};
  std::vector<EstimatedLandmark> lms = {
      {.id = 7, .x_m = 1.0, .y_m = 0.4, .truth_object = "poster_a"},  // duplicate (7 > 2)
      {.id = 2, .x_m = 1.3, .y_m = 0.0, .truth_object = "poster_a"},
      {.id = 4, .x_m = 0.0, .y_m = 2.0, .truth_object = "fridge"},
      {.id = 5, .x_m = 9.0, .y_m = 9.0, .truth_object = "none"},
  };
  const LandmarkMetrics m = ComputeLandmarkMetrics(lms, objects);
  EXPECT_EQ(m.landmarks_mapped, 4);
  EXPECT_EQ(m.objects_mapped, 2);
  EXPECT_EQ(m.duplicate_landmarks, 1);
  EXPECT_EQ(m.false_landmarks, 1);
  EXPECT_NEAR(m.landmark_rmse_m, std::sqrt((0.16 + 0.09 + 0.0) / 3.0), 1e-12);
  // Per object, the first landmark (id 2 for poster_a, 0.3 m off) and the fridge's.
  EXPECT_NEAR(m.object_landmark_rmse_m, std::sqrt((0.09 + 0.0) / 2.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.false_landmark_frac, 0.25);
  EXPECT_DOUBLE_EQ(m.duplicate_landmark_frac, 0.25);
  ASSERT_EQ(m.per_landmark.size(), 4u);
  EXPECT_EQ(m.per_landmark[0].id, 2);
  EXPECT_FALSE(m.per_landmark[0].duplicate);
  EXPECT_EQ(m.per_landmark[3].id, 7);
  EXPECT_TRUE(m.per_landmark[3].duplicate);
  EXPECT_NEAR(m.per_landmark[3].error_m, 0.4, 1e-12);
  EXPECT_TRUE(std::isnan(m.per_landmark[2].error_m));  // id 5, false
}

TEST(LandmarkMetrics, RmseIsNaNWithoutLabelledLandmarks) {
  const LandmarkMetrics m =
      ComputeLandmarkMetrics({{.id = 0, .truth_object = "none"}}, {{"poster_a", {0.0, 0.0}}});
  EXPECT_EQ(m.false_landmarks, 1);
  EXPECT_EQ(m.objects_mapped, 0);
  EXPECT_TRUE(std::isnan(m.landmark_rmse_m));
  EXPECT_TRUE(std::isnan(m.object_landmark_rmse_m));
  EXPECT_DOUBLE_EQ(m.false_landmark_frac, 1.0);
  EXPECT_DOUBLE_EQ(m.duplicate_landmark_frac, 0.0);
}

// A duplicate moves landmark_rmse_m, near its object (down) or far (up), but not
// object_landmark_rmse_m; an empty map has no fractions.
TEST(LandmarkMetrics, ObjectRmseIgnoresDuplicatesEitherWay) {
  const std::map<std::string, Eigen::Vector2d> objects = {{"poster_a", {0.0, 0.0}}};
  const EstimatedLandmark first{.id = 1, .x_m = 0.5, .truth_object = "poster_a"};
  for (const double dup_x : {0.0, 3.0}) {
    const LandmarkMetrics m = ComputeLandmarkMetrics(
        {first, {.id = 2, .x_m = dup_x, .truth_object = "poster_a"}}, objects);
    EXPECT_NEAR(m.object_landmark_rmse_m, 0.5, 1e-12) << dup_x;
    EXPECT_NEAR(m.landmark_rmse_m, std::sqrt((0.25 + dup_x * dup_x) / 2.0), 1e-12) << dup_x;
    EXPECT_DOUBLE_EQ(m.duplicate_landmark_frac, 0.5);
  }
  const LandmarkMetrics empty = ComputeLandmarkMetrics({}, objects);
  EXPECT_TRUE(std::isnan(empty.false_landmark_frac));
  EXPECT_TRUE(std::isnan(empty.duplicate_landmark_frac));
}

TEST(LandmarkMetrics, AnUnknownObjectLabelIsAnError) {
  try {
    ComputeLandmarkMetrics({{.id = 3, .truth_object = "ghost"}}, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ghost"), std::string::npos);
  }
}

}  // namespace
}  // namespace salsa::harness
