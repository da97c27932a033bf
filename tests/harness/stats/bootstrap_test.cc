#include "harness/stats/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "harness/stats/descriptive.h"
#include "tests/harness/stats/stats_test_util.h"

namespace salsa::harness::stats {
namespace {

const std::vector<double> kValues = {0.5, 1.25, 2.0, 3.5, 4.0, 4.75, 6.0, 8.5};

TEST(BootstrapCi, MatchesAnIndependentImplementationBitForBit) {
  // Golden values from a pure-Python re-implementation (mt19937_64, Lemire,
  // Welford mean, type-7 quantiles) with 200 resamples, 90 %, seed 42.
  const Interval mean = BootstrapMeanCi(kValues, 0.9, 200, 42);
  EXPECT_EQ(mean.lo, 2.6234375);
  EXPECT_EQ(mean.hi, 5.128124999999999);
  const Interval median = BootstrapMedianCi(kValues, 0.9, 200, 42);
  EXPECT_EQ(median.lo, 1.625);
  EXPECT_EQ(median.hi, 5.375);
}

TEST(BootstrapCi, MeanAndMedianTogetherEqualTheSeparateIntervals) {
  std::vector<double> odd = kValues;
  odd.push_back(2.0);  // 9 values, with a tie
  for (const auto& v : {kValues, odd, std::vector<double>{3.0}, std::vector<double>{1.0, 2.0}}) {
    const MeanMedianCi both = BootstrapMeanMedianCi(v, 0.9, 300, 7);
    const Interval mean = BootstrapMeanCi(v, 0.9, 300, 7),
                   median = BootstrapMedianCi(v, 0.9, 300, 7);
    EXPECT_NEAR(both.mean.lo, mean.lo, 1e-13 * std::abs(mean.lo));
    EXPECT_NEAR(both.mean.hi, mean.hi, 1e-13 * std::abs(mean.hi));
    EXPECT_EQ(both.median.lo, median.lo);
    EXPECT_EQ(both.median.hi, median.hi);
  }
  EXPECT_TRUE(std::isnan(BootstrapMeanMedianCi({}).median.lo));
  const MeanMedianCi constant = BootstrapMeanMedianCi({0.1, 0.1, 0.1}, 0.95, 100, 3);
  EXPECT_EQ(constant.mean.lo, 0.1);
  EXPECT_EQ(constant.mean.hi, 0.1);
  // Shared draws give the same intervals as drawing per call.
  const BootstrapIndices draws(kValues.size(), 300, 7);
  const MeanMedianCi shared = BootstrapMeanMedianCi(kValues, draws, 0.9);
  const MeanMedianCi own = BootstrapMeanMedianCi(kValues, 0.9, 300, 7);
  EXPECT_EQ(shared.mean.lo, own.mean.lo);
  EXPECT_EQ(shared.median.hi, own.median.hi);
  EXPECT_THROW(BootstrapMeanMedianCi({1.0, 2.0}, draws), std::invalid_argument);
  EXPECT_THROW(BootstrapMeanMedianCi(kValues, 1.5), std::invalid_argument);
}

TEST(BootstrapCi, IsDeterministicForASeedAndVariesWithIt) {
  const Interval a = BootstrapMeanCi(kValues, 0.95, 500, 11);
  const Interval b = BootstrapMeanCi(kValues, 0.95, 500, 11);
  const Interval c = BootstrapMeanCi(kValues, 0.95, 500, 12);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_TRUE(a.lo != c.lo || a.hi != c.hi);
}

TEST(BootstrapCi, OfOneValueOrAConstantIsThatValue) {
  for (const auto& v : {std::vector<double>{3.25}, std::vector<double>(25, 0.1)}) {
    const Interval mean = BootstrapMeanCi(v);
    const Interval median = BootstrapMedianCi(v);
    EXPECT_EQ(mean.lo, v[0]);
    EXPECT_EQ(mean.hi, v[0]);
    EXPECT_EQ(median.lo, v[0]);
    EXPECT_EQ(median.hi, v[0]);
  }
}

TEST(BootstrapCi, OfNothingIsNan) {
  const Interval ci = BootstrapMeanCi({});
  EXPECT_TRUE(std::isnan(ci.lo));
  EXPECT_TRUE(std::isnan(ci.hi));
  EXPECT_TRUE(std::isnan(BootstrapMedianCi({}).lo));
}

TEST(BootstrapCi, RejectsBadParameters) {
  EXPECT_THROW(BootstrapMeanCi(kValues, 0.0), std::invalid_argument);
  EXPECT_THROW(BootstrapMeanCi(kValues, 1.0), std::invalid_argument);
  EXPECT_THROW(BootstrapMeanCi(kValues, std::nan("")), std::invalid_argument);
  EXPECT_THROW(BootstrapMeanCi(kValues, 0.95, 0), std::invalid_argument);
  EXPECT_THROW(BootstrapMedianCi({}, 1.5), std::invalid_argument);  // checked before the data
  EXPECT_THROW(BootstrapCi(kValues, Statistic{}), std::invalid_argument);
}

TEST(BootstrapCi, BracketsTheSampleMeanWithTheNormalTheoryWidth) {
  std::mt19937_64 rng(99);
  const std::vector<double> x = testing::SeededNormals(400, 10.0, 2.0, rng);
  const Summary s = Summarise(x);
  const Interval ci = BootstrapMeanCi(x);
  EXPECT_TRUE(ci.Contains(s.mean));
  // ≈ 2 · 1.96 · sd / √n, within 15 %.
  const double normal_width = 2.0 * 1.959964 * s.sd / std::sqrt(400.0);
  EXPECT_NEAR(ci.Width(), normal_width, 0.15 * normal_width);
}

TEST(BootstrapCi, WiderConfidenceGivesAWiderInterval) {
  const Interval narrow = BootstrapMeanCi(kValues, 0.5);
  const Interval wide = BootstrapMeanCi(kValues, 0.99);
  EXPECT_LT(wide.lo, narrow.lo);
  EXPECT_GT(wide.hi, narrow.hi);
}

TEST(BootstrapCi, TheMeanIntervalCoversTheTrueMeanAtAboutTheNominalRate) {
  // 200 seeded normal samples of size 30: the 95 % CI should cover μ in about
  // 93 % of them (the percentile bootstrap under-covers slightly at n = 30).
  std::mt19937_64 rng(2024);
  int covered = 0;
  constexpr int kSamples = 200;
  for (int i = 0; i < kSamples; ++i) {
    const std::vector<double> x = testing::SeededNormals(30, 5.0, 1.5, rng);
    covered += BootstrapMeanCi(x, 0.95, 1000, 1000 + i).Contains(5.0) ? 1 : 0;
  }
  EXPECT_GE(covered, 170);  // 85 %
  EXPECT_LE(covered, 198);  // 99 %
}

TEST(BootstrapCi, TakesAnyStatistic) {
  // The maximum of a resample never exceeds the sample maximum.
  const Interval ci =
      BootstrapCi(kValues, [](const std::vector<double>& r) { return Summarise(r).max; });
  EXPECT_LE(ci.hi, 8.5);
  EXPECT_GE(ci.lo, 0.5);
}

}  // namespace
}  // namespace salsa::harness::stats
