#include "harness/stats/paired.h"

#include <cmath>
#include <stdexcept>

#include "harness/stats/descriptive.h"

namespace salsa::harness::stats {

PairedComparison ComparePaired(const std::vector<double>& base,
                               const std::vector<double>& candidate, double confidence,
                               int resamples, std::uint64_t seed) {
  if (base.size() != candidate.size()) {
    throw std::invalid_argument("ComparePaired: base and candidate differ in size");
  }
  std::vector<double> d(base.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = candidate[i] - base[i];
  PairedComparison c;
  // Validates confidence and resamples even for an empty input.
  c.median_difference_ci = BootstrapMedianCi(d, confidence, resamples, seed);
  c.n = static_cast<int>(d.size());
  c.median_difference = Median(d);
  c.test = SignedRankTest(d);
  return c;
}

Verdict Judge(const PairedComparison& comparison, bool lower_is_better, double tolerance,
              double alpha) {
  if (!(tolerance >= 0.0)) throw std::invalid_argument("Judge: tolerance must be >= 0");
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("Judge: alpha must lie in (0, 1)");
  if (comparison.n == 0 || !std::isfinite(comparison.median_difference) ||
      !(comparison.test.p_value < alpha)) {
    return Verdict::kNoDetectableChange;
  }
  const double gain =
      lower_is_better ? -comparison.median_difference : comparison.median_difference;
  if (gain > tolerance) return Verdict::kBetter;
  if (gain < -tolerance) return Verdict::kWorse;
  return Verdict::kNoDetectableChange;
}

const char* VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kBetter:
      return "better";
    case Verdict::kWorse:
      return "worse";
    case Verdict::kNoDetectableChange:
      return "no detectable change";
  }
  return "?";
}

}  // namespace salsa::harness::stats
