#include "harness/stats/random_index.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace salsa::harness::stats {
namespace {

TEST(Mt19937_64, IsTheStandardsEngine) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
}

TEST(UniformIndex, MatchesAnIndependentImplementationExactly) {
  // Golden values from a pure-Python mt19937_64 + Lemire written for this test.
  std::mt19937_64 rng(20261215);
  const std::vector<std::uint64_t> expected = {8, 8, 6, 7, 5, 0, 6, 5, 8, 4, 3, 6};
  for (std::uint64_t e : expected) EXPECT_EQ(UniformIndex(rng, 10), e);
}

TEST(UniformIndex, RejectsDrawsForABoundJustAboveHalfTheRange) {
  // bound = 2^63 + 1 rejects almost half the draws: this exercises the loop.
  std::mt19937_64 rng(7);
  const std::uint64_t bound = (std::uint64_t{1} << 63) + 1;
  const std::vector<std::uint64_t> expected = {8755758169312616625ULL, 8226447053392166523ULL,
                                               1303000185656569710ULL, 8307587821880615459ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(UniformIndex(rng, bound), e);
}

TEST(UniformIndex, OfBoundOneIsAlwaysZero) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(UniformIndex(rng, 1), 0u);
}

TEST(UniformIndex, IsUniformOverASmallBound) {
  std::mt19937_64 rng(3);
  constexpr int kBound = 7;
  constexpr int kDraws = 70000;
  std::vector<int> counts(kBound, 0);
  for (int i = 0; i < kDraws; ++i) {
    const std::uint64_t k = UniformIndex(rng, kBound);
    ASSERT_LT(k, kBound);
    ++counts[k];
  }
  // Pearson χ² with 6 dof: the 0.999 quantile is 22.46.
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - 10000.0) * (c - 10000.0) / 10000.0;
  EXPECT_LT(chi2, 22.46);
}

TEST(UniformIndex, RejectsAZeroBound) {
  std::mt19937_64 rng(1);
  EXPECT_THROW(UniformIndex(rng, 0), std::invalid_argument);
}

}  // namespace
}  // namespace salsa::harness::stats
