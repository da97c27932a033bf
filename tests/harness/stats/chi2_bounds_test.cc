#include "harness/stats/chi2_bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace salsa::harness::stats {
namespace {

// Reference values: printed χ² tables (0.025 and 0.975 quantiles).
TEST(AneesBounds, OneRunIsTheChiSquareQuantilesOfDof) {
  const Interval three = AneesBounds(3, 1);
  EXPECT_NEAR(three.lo, 0.2158, 5e-5);
  EXPECT_NEAR(three.hi, 9.3484, 5e-5);
  const Interval two = AneesBounds(2, 1);
  EXPECT_NEAR(two.lo, 0.0506, 5e-5);
  EXPECT_NEAR(two.hi, 7.3778, 5e-5);
}

TEST(AneesBounds, TenRunsDivideTheQuantilesOfThirtyDofByTen) {
  // χ²(30): 16.791, 46.979.
  const Interval b = AneesBounds(3, 10);
  EXPECT_NEAR(b.lo, 1.6791, 5e-4);
  EXPECT_NEAR(b.hi, 4.6979, 5e-4);
}

TEST(AneesBounds, TwoDofIsTheExponentialInClosedForm) {
  // χ²(2) is exponential with mean 2: F⁻¹(p) = −2 ln(1 − p).
  const Interval b = AneesBounds(2, 1, 0.9);
  EXPECT_NEAR(b.lo, -2.0 * std::log(0.95), 1e-12);
  EXPECT_NEAR(b.hi, -2.0 * std::log(0.05), 1e-12);
}

TEST(AneesBounds, NarrowsAroundDofAsRunsGrow) {
  double previous_width = 1e300;
  for (int runs : {1, 2, 5, 10, 50, 200, 1000}) {
    const Interval b = AneesBounds(3, runs);
    EXPECT_LT(b.lo, 3.0);
    EXPECT_GT(b.hi, 3.0);
    EXPECT_LT(b.Width(), previous_width) << runs;
    previous_width = b.Width();
  }
  EXPECT_LT(previous_width, 0.4);  // 1000 runs: ≈ 2·1.96·√(6/1000) = 0.30
}

TEST(AneesBounds, WidensWithConfidence) {
  EXPECT_LT(AneesBounds(3, 10, 0.9).Width(), AneesBounds(3, 10, 0.99).Width());
}

TEST(AneesBounds, RejectsBadParameters) {
  EXPECT_THROW(AneesBounds(0, 1), std::invalid_argument);
  EXPECT_THROW(AneesBounds(3, 0), std::invalid_argument);
  EXPECT_THROW(AneesBounds(3, 10, 1.0), std::invalid_argument);
  EXPECT_THROW(AneesBounds(3, 10, -0.5), std::invalid_argument);
}

}  // namespace
}  // namespace salsa::harness::stats
