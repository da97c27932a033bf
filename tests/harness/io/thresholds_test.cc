#include "harness/io/thresholds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace salsa::harness {
namespace {

const std::map<std::string, double> kMetrics = {
    {"ate_rmse_m", 0.12},
    {"detection_recall", 0.5},
    {"landmarks_mapped", 9},
    {"landmark_rmse_m", std::numeric_limits<double>::quiet_NaN()}};

TEST(CheckThresholds, ReportsEachMissedBoundWithAMessage) {
  const auto failures = CheckThresholds(kMetrics, {{"ate_rmse_m", std::nullopt, 0.10},
                                                   {"detection_recall", 0.8, std::nullopt},
                                                   {"landmarks_mapped", 5, 12}});
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_EQ(failures[0].metric, "ate_rmse_m");
  EXPECT_DOUBLE_EQ(failures[0].value, 0.12);
  EXPECT_DOUBLE_EQ(failures[0].bound, 0.10);
  EXPECT_TRUE(failures[0].is_max);
  EXPECT_EQ(failures[0].message, "ate_rmse_m 0.12 > 0.1");
  EXPECT_EQ(failures[1].message, "detection_recall 0.5 < 0.8");
  EXPECT_FALSE(failures[1].is_max);
}

TEST(CheckThresholds, BoundsAreInclusive) {
  EXPECT_TRUE(CheckThresholds(kMetrics, {{"ate_rmse_m", 0.12, 0.12}}).empty());
}

TEST(CheckThresholds, AnUndefinedMetricFailsOnce) {
  const auto failures = CheckThresholds(kMetrics, {{"landmark_rmse_m", 0.0, 0.1}});
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_TRUE(std::isnan(failures[0].value));
  EXPECT_EQ(failures[0].message, "landmark_rmse_m nan (undefined), must be <= 0.1");
}

TEST(CheckThresholds, AnUnknownMetricIsAnErrorNamingIt) {
  try {
    CheckThresholds(kMetrics, {{"ate_rmse", std::nullopt, 0.1}});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'ate_rmse'"), std::string::npos) << e.what();
  }
}

TEST(Threshold, NeedsABoundAndBoundsInOrder) {
  EXPECT_EQ(Threshold({"ate_rmse_m", std::nullopt, std::nullopt}).Validate(), "needs min or max");
  EXPECT_EQ(Threshold({"ate_rmse_m", 0.5, 0.1}).Validate(), "min is greater than max");
  EXPECT_FALSE(Threshold({"ate_rmse_m", 0.1, 0.1}).Validate().has_value());
  EXPECT_FALSE(Threshold({"ate_rmse_m", std::nullopt, 0.1}).Validate().has_value());
  EXPECT_FALSE(Threshold({"ate_rmse_m", 0.1, std::nullopt}).Validate().has_value());
}

TEST(DescribeBound, SaysWhichSideIsAllowed) {
  EXPECT_EQ(DescribeBound({"m", std::nullopt, 0.1}), "<= 0.1");
  EXPECT_EQ(DescribeBound({"m", 0.8, std::nullopt}), ">= 0.8");
  EXPECT_EQ(DescribeBound({"m", 0.2, 0.9}), "in [0.2, 0.9]");
}

}  // namespace
}  // namespace salsa::harness
