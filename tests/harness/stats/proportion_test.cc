#include "harness/stats/proportion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace salsa::harness::stats {
namespace {

// Reference values: the Wilson formula evaluated in Python with
// statistics.NormalDist().inv_cdf (independent of Boost), and the published
// 9/10 → [0.596, 0.982], 5/10 → [0.237, 0.763].
TEST(WilsonInterval, MatchesKnownValues) {
  const Interval a = WilsonInterval(9, 10);
  EXPECT_NEAR(a.lo, 0.5958499732047616, 1e-9);
  EXPECT_NEAR(a.hi, 0.982123786904927, 1e-9);
  const Interval b = WilsonInterval(5, 10);
  EXPECT_NEAR(b.lo, 0.23659309051256405, 1e-9);
  EXPECT_NEAR(b.hi, 0.763406909487436, 1e-9);
  const Interval c = WilsonInterval(1, 3);
  EXPECT_NEAR(c.lo, 0.06149194472039632, 1e-9);
  EXPECT_NEAR(c.hi, 0.7923403991979523, 1e-9);
}

TEST(WilsonInterval, NoSuccessesStartsAtExactlyZero) {
  const Interval ci = WilsonInterval(0, 10);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_NEAR(ci.hi, 0.27753279986288915, 1e-9);
}

TEST(WilsonInterval, AllSuccessesEndsAtExactlyOne) {
  const Interval ci = WilsonInterval(20, 20);
  EXPECT_NEAR(ci.lo, 0.8388748419471808, 1e-9);
  EXPECT_EQ(ci.hi, 1.0);
}

TEST(WilsonInterval, NarrowsWithMoreTrialsAndWidensWithConfidence) {
  EXPECT_LT(WilsonInterval(90, 100).Width(), WilsonInterval(9, 10).Width());
  EXPECT_LT(WilsonInterval(9, 10, 0.9).Width(), WilsonInterval(9, 10, 0.99).Width());
}

TEST(WilsonInterval, OfNoTrialsIsNan) {
  const Interval ci = WilsonInterval(0, 0);
  EXPECT_TRUE(std::isnan(ci.lo));
  EXPECT_TRUE(std::isnan(ci.hi));
}

TEST(WilsonInterval, RejectsImpossibleCountsAndConfidences) {
  EXPECT_THROW(WilsonInterval(11, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(-1, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(0, -1), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(5, 10, 0.0), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(5, 10, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace salsa::harness::stats
