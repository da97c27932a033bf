#include "harness/io/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

namespace salsa::harness {
namespace {

TEST(FormatNumber, UsesSignificantDigitsAndNamesNonFiniteValues) {
  EXPECT_EQ(FormatNumber(0.1234567891234), "0.123456789");
  EXPECT_EQ(FormatNumber(12.0), "12");
  EXPECT_EQ(FormatNumber(1e-5, 3), "1e-05");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatNumberExact, ReadsBackBitForBit) {
  EXPECT_EQ(FormatNumberExact(0.1), "0.1");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    const double v = u(rng) * std::pow(10.0, static_cast<int>(rng() % 20) - 10);
    EXPECT_EQ(std::strtod(FormatNumberExact(v).c_str(), nullptr), v);
  }
}

TEST(RoundToSignificant, RoundsToTheGivenDigits) {
  EXPECT_DOUBLE_EQ(RoundToSignificant(0.123456789, 3), 0.123);
  EXPECT_DOUBLE_EQ(RoundToSignificant(98765.4321, 2), 99000.0);
  EXPECT_TRUE(std::isnan(RoundToSignificant(std::nan(""), 3)));
}

}  // namespace
}  // namespace salsa::harness
