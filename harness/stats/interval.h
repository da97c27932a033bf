// Interval: a closed interval [lo, hi], the result of every interval estimate
// in harness/stats (bootstrap, Wilson, chi-square bounds). An estimate that is
// undefined (no data) is the interval [NaN, NaN].
#pragma once

#include <limits>

namespace salsa::harness::stats {

struct Interval {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();

  bool Contains(double x) const { return lo <= x && x <= hi; }
  double Width() const { return hi - lo; }
};

// Throws std::invalid_argument unless 0 < confidence < 1 (NaN is rejected).
void RequireConfidence(double confidence, const char* function);

}  // namespace salsa::harness::stats
