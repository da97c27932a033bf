#include "harness/io/number_format.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace salsa::harness {

std::string FormatNumber(double v, int significant_digits) {
  assert(significant_digits >= 1 && significant_digits <= 17);
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, v);
  return buf;
}

std::string FormatNumberExact(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  assert(res.ec == std::errc());
  return std::string(buf, res.ptr);
}

double RoundToSignificant(double v, int significant_digits) {
  if (!std::isfinite(v)) return v;
  return std::strtod(FormatNumber(v, significant_digits).c_str(), nullptr);
}

}  // namespace salsa::harness
