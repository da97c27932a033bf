// WilsonInterval: the Wilson score interval for a binomial proportion
// (Wilson 1927), e.g. the share of a sweep's trials that passed.
//
// With p̂ = successes / trials, n = trials and z = Φ⁻¹((1 + confidence) / 2)
// (Boost.Math's normal quantile):
//   centre = (p̂ + z²/(2n)) / (1 + z²/n)
//   half   = z / (1 + z²/n) · sqrt( p̂(1 − p̂)/n + z²/(4n²) )
//   CI     = [centre − half, centre + half]
// clamped to [0, 1], with lo = 0 exactly when successes = 0 and hi = 1 exactly
// when successes = trials (where the formula gives them up to rounding).
//
// trials = 0 gives [NaN, NaN]. Throws std::invalid_argument unless
// 0 ≤ successes ≤ trials and 0 < confidence < 1.
#pragma once

#include "harness/stats/interval.h"

namespace salsa::harness::stats {

Interval WilsonInterval(int successes, int trials, double confidence = 0.95);

}  // namespace salsa::harness::stats
