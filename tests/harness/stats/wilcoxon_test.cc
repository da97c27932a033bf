#include "harness/stats/wilcoxon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace salsa::harness::stats {
namespace {

TEST(SignedRankNullCounts, MatchesBruteForceOverEverySignAssignment) {
  for (int n = 0; n <= 12; ++n) {
    std::vector<std::uint64_t> brute(n * (n + 1) / 2 + 1, 0);
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
      int w = 0;
      for (int r = 1; r <= n; ++r) w += (mask >> (r - 1)) & 1u ? r : 0;
      ++brute[w];
    }
    EXPECT_EQ(SignedRankNullCounts(n), brute) << "n = " << n;
  }
  EXPECT_THROW(SignedRankNullCounts(-1), std::invalid_argument);
  EXPECT_THROW(SignedRankNullCounts(63), std::invalid_argument);
}

TEST(SignedRankNullCounts, SumsToTwoToTheN) {
  std::uint64_t total = 0;
  for (std::uint64_t c : SignedRankNullCounts(25)) total += c;
  EXPECT_EQ(total, std::uint64_t{1} << 25);
}

// Brute-force exact two-sided p: 2·min(P(W ≤ w), P(W ≥ w)) over all 2^n signs.
double BruteForceP(int n, int w) {
  int at_most = 0, at_least = 0;
  for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
    int s = 0;
    for (int r = 1; r <= n; ++r) s += (mask >> (r - 1)) & 1u ? r : 0;
    at_most += s <= w;
    at_least += s >= w;
  }
  return std::min(1.0, 2.0 * std::min(at_most, at_least) / std::ldexp(1.0, n));
}

TEST(SignedRankTest, AllPositiveFiveIsTheSmallestExactP) {
  const SignedRankResult r = SignedRankTest({1, 2, 3, 4, 5});
  EXPECT_EQ(r.n, 5);
  EXPECT_EQ(r.w_plus, 15);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.p_value, 0.0625);  // 2 / 2^5
}

TEST(SignedRankTest, OneNegativeOfSixIsTwiceTwoOverSixtyFour) {
  const SignedRankResult r = SignedRankTest({-1, 2, 3, 4, 5, 6});
  EXPECT_EQ(r.w_plus, 20);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.p_value, 0.0625);
  EXPECT_DOUBLE_EQ(r.p_value, BruteForceP(6, 20));
}

TEST(SignedRankTest, MatchesRsWilcoxTestExample) {
  // R ?wilcox.test (Hollander & Wolfe, depression scale): V = 40, one-sided
  // p = 0.01953, so two-sided 0.0390625 = 20/512.
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const SignedRankResult r = SignedRankTest(y, x);  // d = x − y
  EXPECT_EQ(r.n, 9);
  EXPECT_EQ(r.w_plus, 40);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.p_value, 0.0390625);
}

TEST(SignedRankTest, ExactPMatchesBruteForceForEverySignPatternOfEight) {
  for (std::uint32_t mask = 0; mask < 256; ++mask) {
    std::vector<double> d;
    int w = 0;
    for (int r = 1; r <= 8; ++r) {
      const bool positive = (mask >> (r - 1)) & 1u;
      d.push_back(positive ? r * 0.5 : -r * 0.5);
      w += positive ? r : 0;
    }
    const SignedRankResult res = SignedRankTest(d);
    EXPECT_EQ(res.w_plus, w);
    EXPECT_DOUBLE_EQ(res.p_value, BruteForceP(8, w)) << "mask " << mask;
  }
}

TEST(SignedRankTest, DropsZeroDifferences) {
  const SignedRankResult r = SignedRankTest({0.0, 1, 0.0, 2, 3, 4, 5, 0.0});
  EXPECT_EQ(r.n, 5);
  EXPECT_EQ(r.w_plus, 15);
  EXPECT_DOUBLE_EQ(r.p_value, 0.0625);
}

TEST(SignedRankTest, NoNonZeroDifferenceGivesPOne) {
  for (const auto& d : {std::vector<double>{}, std::vector<double>{0.0, 0.0}}) {
    const SignedRankResult r = SignedRankTest(d);
    EXPECT_EQ(r.n, 0);
    EXPECT_EQ(r.w_plus, 0.0);
    EXPECT_EQ(r.p_value, 1.0);
  }
}

TEST(SignedRankTest, AllTiedMagnitudesUseTheTieCorrectedNormal) {
  // Ten ties at rank 5.5: W+ = 55, μ = 27.5, σ² = 96.25 − 990/48 = 75.625,
  // z = 27/√75.625 = 3.10478, p = 2(1 − Φ(z)).
  const SignedRankResult r = SignedRankTest(std::vector<double>(10, 1.0));
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.w_plus, 55);
  EXPECT_NEAR(r.p_value, 0.0019041950430045418, 1e-9);
}

TEST(SignedRankTest, MixedTiesGetAverageRanks) {
  // |d| ranks: 1,1 → 1.5; 2,2,2 → 4; 3 → 6; 4 → 7; 5 → 8. W+ = 30 (the 3 is
  // negative). σ² = 51 − (6 + 24)/48; z = 11.5/σ = 1.62028.
  const SignedRankResult r = SignedRankTest({1, 1, 2, 2, 2, -3, 4, 5});
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 8);
  EXPECT_DOUBLE_EQ(r.w_plus, 30);
  EXPECT_NEAR(r.p_value, 0.10517195130866042, 1e-9);
}

TEST(SignedRankTest, MoreThanTwentyFiveUsesTheNormal) {
  std::vector<double> d;
  for (int i = 1; i <= 30; ++i) d.push_back(i);
  const SignedRankResult r = SignedRankTest(d);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.w_plus, 465);
  EXPECT_NEAR(r.p_value, 1.8253714562099788e-06, 1e-11);
  // 26 with the five smallest negative: W+ = 336, z = 4.06368.
  std::vector<double> e;
  for (int i = 1; i <= 26; ++i) e.push_back(i <= 5 ? -i : i);
  EXPECT_NEAR(SignedRankTest(e).p_value, 4.8305792677005854e-05, 1e-10);
}

TEST(SignedRankTest, TheSignOfEveryDifferenceFlippedGivesTheSameP) {
  const std::vector<double> d = {0.3, -1.2, 2.5, 0.7, 1.9, -0.4, 3.1};
  std::vector<double> flipped;
  for (double x : d) flipped.push_back(-x);
  EXPECT_DOUBLE_EQ(SignedRankTest(d).p_value, SignedRankTest(flipped).p_value);
  EXPECT_DOUBLE_EQ(SignedRankTest(d).w_plus + SignedRankTest(flipped).w_plus, 28);
}

TEST(SignedRankTest, RejectsUnequalSizes) {
  EXPECT_THROW(SignedRankTest({1.0, 2.0}, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace salsa::harness::stats
