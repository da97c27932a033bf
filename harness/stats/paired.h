// ComparePaired / Judge: did a candidate sweep change a metric against a base
// sweep, trial by trial (the same scenario × seed × variant in both)?
//
// ComparePaired: d_i = candidate_i − base_i over the n pairs (zeros included).
//   median_difference    = type-7 median of d (descriptive.h)
//   median_difference_ci = percentile bootstrap of that median, resampling
//                          pairs (which is resampling the d_i; bootstrap.h)
//   test                 = Wilcoxon signed-rank test of d (wilcoxon.h)
// Inputs must be finite (a pair with a NaN on either side is dropped by the
// caller). Empty inputs give n = 0, NaN median and CI, test.p_value = 1.
// Throws std::invalid_argument if the sizes differ, or for a bad confidence /
// resamples (as bootstrap.h).
//
// Judge: with Δ = median_difference oriented so that positive is an
// improvement, g = (lower_is_better ? −Δ : Δ):
//   kBetter              if n > 0, test.p_value < alpha and g >  tolerance
//   kWorse               if n > 0, test.p_value < alpha and g < −tolerance
//   kNoDetectableChange  otherwise (not significant, or a significant change no
//                        larger than the tolerance, in the metric's units).
// For lower_is_better, kWorse is "p < alpha and Δ > tolerance". The direction
// is the median's; the test only decides whether there is a change at all.
// Throws std::invalid_argument unless tolerance ≥ 0 and 0 < alpha < 1.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "harness/stats/bootstrap.h"
#include "harness/stats/interval.h"
#include "harness/stats/wilcoxon.h"

namespace salsa::harness::stats {

struct PairedComparison {
  int n = 0;  // pairs, zero differences included (test.n excludes them)
  double median_difference = std::numeric_limits<double>::quiet_NaN();
  Interval median_difference_ci;
  SignedRankResult test;
};

PairedComparison ComparePaired(const std::vector<double>& base,
                               const std::vector<double>& candidate, double confidence = 0.95,
                               int resamples = kDefaultResamples,
                               std::uint64_t seed = kDefaultBootstrapSeed);

enum class Verdict { kBetter, kWorse, kNoDetectableChange };

Verdict Judge(const PairedComparison& comparison, bool lower_is_better, double tolerance,
              double alpha = 0.05);

const char* VerdictName(Verdict verdict);  // "better", "worse", "no detectable change"

}  // namespace salsa::harness::stats
