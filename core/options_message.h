// The message an options struct's Validate() returns for a broken field, in
// one style: "<field> must be <rule> (got <value>)", the value printed with up
// to 10 significant digits (1e-08, not 0.000000).
#pragma once

#include <cmath>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>

namespace salsa::core {

// "<field> must be <rule> (got <value>)", from "<field> must be <rule>" and the value.
template <typename T>
std::string WithValue(const std::string& field_must_be_rule, const T& value) {
  std::ostringstream s;
  s.precision(10);
  s << field_must_be_rule << " (got " << value << ")";
  return s.str();
}

// A closed or half-open interval of valid values: [lo, hi], (lo, hi], ...
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
};
// [lo, hi]
inline Range Closed(double lo, double hi) {
  return {lo, hi, false, false};
}
// (lo, hi]
inline Range OpenLow(double lo, double hi) {
  return {lo, hi, true, false};
}
// [lo, hi)
inline Range OpenHigh(double lo, double hi) {
  return {lo, hi, false, true};
}
// (lo, hi)
inline Range Open(double lo, double hi) {
  return {lo, hi, true, true};
}

// nullopt when `value` is finite and inside `r`, else "<field> must be in [lo, hi] (got v)".
template <typename T>
std::optional<std::string> OutOfRange(const std::string& field, T value, Range r) {
  const double v = static_cast<double>(value);
  const bool ok =
      std::isfinite(v) && (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
  if (ok) return std::nullopt;
  std::ostringstream rule;
  rule.precision(10);
  rule << field << " must be in " << (r.lo_open ? "(" : "[") << r.lo << ", " << r.hi
       << (r.hi_open ? ")" : "]");
  return WithValue(rule.str(), value);
}

// The first message of `checks` (the first broken field in the order given),
// nullopt when every check passed: Validate() { return FirstError({OutOfRange(...), ...}); }
inline std::optional<std::string> FirstError(
    std::initializer_list<std::optional<std::string>> checks) {
  for (const auto& e : checks) {
    if (e) return e;
  }
  return std::nullopt;
}

}  // namespace salsa::core
