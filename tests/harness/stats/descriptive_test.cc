#include "harness/stats/descriptive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace salsa::harness::stats {
namespace {

// Reference values: numpy.percentile(x, 100q) (default "linear" = type 7) and
// Python's statistics.quantiles(x, n=10 / n=4, method="inclusive").
const std::vector<double> kData = {3, 1, 4, 1, 5, 9, 2, 6};  // sorted: 1 1 2 3 4 5 6 9

TEST(Quantile, InterpolatesLinearlyBetweenOrderStatisticsLikeNumpy) {
  EXPECT_DOUBLE_EQ(Quantile(kData, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(kData, 0.5), 3.5);
  EXPECT_DOUBLE_EQ(Quantile(kData, 0.75), 5.25);
  EXPECT_DOUBLE_EQ(Quantile(kData, 0.2), 1.4);
  EXPECT_DOUBLE_EQ(Quantile(kData, 0.3), 2.1);
  EXPECT_DOUBLE_EQ(Quantile(kData, 0.9), 6.9);
}

TEST(Quantile, EndsAreTheMinimumAndMaximum) {
  EXPECT_EQ(Quantile(kData, 0.0), 1.0);
  EXPECT_EQ(Quantile(kData, 1.0), 9.0);
  EXPECT_EQ(Quantile({7.5}, 0.3), 7.5);
}

TEST(Quantile, IsNanForAnEmptyInput) {
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
}

TEST(Quantile, RejectsAProbabilityOutsideZeroOne) {
  EXPECT_THROW(Quantile(kData, -0.01), std::invalid_argument);
  EXPECT_THROW(Quantile(kData, 1.01), std::invalid_argument);
  EXPECT_THROW(Quantile(kData, std::nan("")), std::invalid_argument);
  EXPECT_THROW(Quantile({}, 2.0), std::invalid_argument);
}

TEST(Quantile, OfAnOddCountMedianIsTheMiddleValue) {
  EXPECT_EQ(Median({5, 1, 3}), 3.0);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
}

TEST(Summarise, ReportsEveryFieldOfAKnownSample) {
  const Summary s = Summarise(kData);
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 3.875);
  EXPECT_NEAR(s.sd, 2.748376143938713, 1e-12);  // statistics.stdev
  EXPECT_DOUBLE_EQ(s.median, 3.5);
  EXPECT_DOUBLE_EQ(s.p10, 1.0);
  EXPECT_DOUBLE_EQ(s.p90, 6.9);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(Summarise, OfOneValueHasNoSd) {
  const Summary s = Summarise({2.5});
  EXPECT_EQ(s.n, 1);
  EXPECT_EQ(s.mean, 2.5);
  EXPECT_TRUE(std::isnan(s.sd));
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.p10, 2.5);
  EXPECT_EQ(s.p90, 2.5);
}

TEST(Summarise, OfNothingIsAllNan) {
  const Summary s = Summarise({});
  EXPECT_EQ(s.n, 0);
  for (double v : {s.mean, s.sd, s.median, s.p10, s.p90, s.min, s.max}) EXPECT_TRUE(std::isnan(v));
}

TEST(Summarise, OfAConstantIsExactlyThatConstantWithZeroSd) {
  const Summary s = Summarise(std::vector<double>(37, 0.1));
  EXPECT_EQ(s.mean, 0.1);
  EXPECT_EQ(s.sd, 0.0);
  EXPECT_EQ(s.median, 0.1);
  EXPECT_EQ(Mean(std::vector<double>(37, 0.1)), 0.1);
}

TEST(Summarise, SdIsStableForALargeOffset) {
  // Var{1e9 + 4, 1e9 + 7, 1e9 + 13, 1e9 + 16} = 30: a naive Σx² − n·mean² loses it.
  const Summary s = Summarise({1e9 + 4, 1e9 + 7, 1e9 + 13, 1e9 + 16});
  EXPECT_NEAR(s.sd, std::sqrt(30.0), 1e-9);
  EXPECT_DOUBLE_EQ(s.mean, 1e9 + 10);
}

TEST(Mean, IsNanForAnEmptyInput) {
  EXPECT_TRUE(std::isnan(Mean({})));
}

}  // namespace
}  // namespace salsa::harness::stats
