// Fixed number formatting for every file the harness writes, so that the same
// numbers always give the same bytes (printf "%.*g" does not depend on the
// locale's digit grouping, and we never use the stream's default precision).
#pragma once

#include <string>

namespace salsa::harness {

// printf("%.*g", significant_digits, v): "0.123456789", "1e-05", "12".
// NaN is "nan", infinities "inf" / "-inf". significant_digits in [1, 17].
std::string FormatNumber(double v, int significant_digits = 9);

// The shortest text that reads back as exactly v (std::to_chars): "0.1",
// "1e-05", "123.456789012345". Unique for each double, so as deterministic as
// FormatNumber, and lossless. NaN is "nan", infinities "inf" / "-inf".
std::string FormatNumberExact(double v);

// v rounded to `significant_digits` significant decimal digits (the double
// nearest FormatNumber(v, significant_digits)). NaN and infinities unchanged.
double RoundToSignificant(double v, int significant_digits);

}  // namespace salsa::harness
