#include "harness/stats/paired.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "tests/harness/stats/stats_test_util.h"

namespace salsa::harness::stats {
namespace {

TEST(ComparePaired, DifferencesAreCandidateMinusBase) {
  const std::vector<double> base = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  const std::vector<double> cand = {0.0, 4.0, 6.0, 8.0, 10.0, 12.0};  // d = −1, 2, 3, 4, 5, 6
  const PairedComparison c = ComparePaired(base, cand);
  EXPECT_EQ(c.n, 6);
  EXPECT_DOUBLE_EQ(c.median_difference, 3.5);
  EXPECT_EQ(c.test.n, 6);
  EXPECT_EQ(c.test.w_plus, 20);
  EXPECT_DOUBLE_EQ(c.test.p_value, 0.0625);
  EXPECT_TRUE(c.median_difference_ci.Contains(c.median_difference));
  EXPECT_GE(c.median_difference_ci.lo, -1.0);
  EXPECT_LE(c.median_difference_ci.hi, 6.0);
}

TEST(ComparePaired, CountsZeroDifferencesInNButNotInTheTest) {
  const PairedComparison c = ComparePaired({1, 2, 3, 4}, {1, 2, 4, 5});
  EXPECT_EQ(c.n, 4);
  EXPECT_EQ(c.test.n, 2);
  EXPECT_DOUBLE_EQ(c.median_difference, 0.5);
}

TEST(ComparePaired, IsDeterministicForASeed) {
  std::mt19937_64 rng(5);
  const std::vector<double> base = testing::SeededNormals(40, 1.0, 0.2, rng);
  const std::vector<double> cand = testing::SeededNormals(40, 1.1, 0.2, rng);
  const PairedComparison a = ComparePaired(base, cand, 0.95, 500, 77);
  const PairedComparison b = ComparePaired(base, cand, 0.95, 500, 77);
  EXPECT_EQ(a.median_difference_ci.lo, b.median_difference_ci.lo);
  EXPECT_EQ(a.median_difference_ci.hi, b.median_difference_ci.hi);
  EXPECT_EQ(a.test.p_value, b.test.p_value);
}

TEST(ComparePaired, OfNothingIsNanWithPOne) {
  const PairedComparison c = ComparePaired({}, {});
  EXPECT_EQ(c.n, 0);
  EXPECT_TRUE(std::isnan(c.median_difference));
  EXPECT_TRUE(std::isnan(c.median_difference_ci.lo));
  EXPECT_EQ(c.test.p_value, 1.0);
  EXPECT_EQ(Judge(c, true, 0.0), Verdict::kNoDetectableChange);
}

TEST(ComparePaired, RejectsUnequalLengthsAndBadParameters) {
  EXPECT_THROW(ComparePaired({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(ComparePaired({1, 2}, {1, 3}, 1.0), std::invalid_argument);
  EXPECT_THROW(ComparePaired({1, 2}, {1, 3}, 0.95, 0), std::invalid_argument);
}

// A comparison with a chosen median difference and p-value.
PairedComparison Made(double median_difference, double p) {
  PairedComparison c;
  c.n = 20;
  c.median_difference = median_difference;
  c.test.n = 20;
  c.test.p_value = p;
  return c;
}

TEST(Judge, LowerIsBetter) {
  EXPECT_EQ(Judge(Made(+0.2, 0.01), true, 0.1), Verdict::kWorse);
  EXPECT_EQ(Judge(Made(-0.2, 0.01), true, 0.1), Verdict::kBetter);
  EXPECT_EQ(Judge(Made(+0.05, 0.01), true, 0.1), Verdict::kNoDetectableChange);  // within tolerance
  EXPECT_EQ(Judge(Made(-0.05, 0.01), true, 0.1), Verdict::kNoDetectableChange);
  EXPECT_EQ(Judge(Made(+0.2, 0.2), true, 0.1), Verdict::kNoDetectableChange);  // not significant
}

TEST(Judge, HigherIsBetter) {
  EXPECT_EQ(Judge(Made(+0.2, 0.01), false, 0.1), Verdict::kBetter);
  EXPECT_EQ(Judge(Made(-0.2, 0.01), false, 0.1), Verdict::kWorse);
  EXPECT_EQ(Judge(Made(-0.2, 0.06), false, 0.1), Verdict::kNoDetectableChange);
}

TEST(Judge, BoundariesAreStrict) {
  EXPECT_EQ(Judge(Made(0.1, 0.01), true, 0.1), Verdict::kNoDetectableChange);  // Δ = tolerance
  EXPECT_EQ(Judge(Made(0.2, 0.05), true, 0.1), Verdict::kNoDetectableChange);  // p = alpha
  EXPECT_EQ(Judge(Made(0.2, 0.05), true, 0.1, 0.1), Verdict::kWorse);
  EXPECT_EQ(Judge(Made(1e-9, 0.01), true, 0.0), Verdict::kWorse);  // zero tolerance
  EXPECT_EQ(Judge(Made(0.0, 0.01), true, 0.0), Verdict::kNoDetectableChange);
}

TEST(Judge, RejectsBadParameters) {
  EXPECT_THROW(Judge(Made(0.2, 0.01), true, -0.1), std::invalid_argument);
  EXPECT_THROW(Judge(Made(0.2, 0.01), true, std::nan("")), std::invalid_argument);
  EXPECT_THROW(Judge(Made(0.2, 0.01), true, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(Judge(Made(0.2, 0.01), true, 0.1, 1.0), std::invalid_argument);
}

TEST(Judge, DetectsARealShiftEndToEnd) {
  // 30 trials, candidate ATE 0.02 m lower with 0.005 m noise: better beyond 0.01.
  std::mt19937_64 rng(31);
  const std::vector<double> base = testing::SeededNormals(30, 0.10, 0.01, rng);
  std::vector<double> cand = base;
  const std::vector<double> noise = testing::SeededNormals(30, -0.02, 0.005, rng);
  for (std::size_t i = 0; i < cand.size(); ++i) cand[i] += noise[i];
  const PairedComparison c = ComparePaired(base, cand);
  EXPECT_LT(c.test.p_value, 1e-4);
  EXPECT_LT(c.median_difference_ci.hi, -0.01);
  EXPECT_EQ(Judge(c, true, 0.01), Verdict::kBetter);
  EXPECT_EQ(Judge(c, false, 0.01), Verdict::kWorse);
  EXPECT_EQ(Judge(c, true, 0.05), Verdict::kNoDetectableChange);
  EXPECT_STREQ(VerdictName(Judge(c, true, 0.01)), "better");
}

}  // namespace
}  // namespace salsa::harness::stats
