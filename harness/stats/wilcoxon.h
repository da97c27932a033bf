// The Wilcoxon signed-rank test of paired differences d_i = candidate_i − base_i
// (H0: the d_i are symmetric about 0).
//
// Zeros: Wilcoxon's method ("wilcox" in scipy): pairs with d_i = 0 are dropped
// before ranking; n is the number of non-zero differences.
// Ranks: |d_i| ranked 1…n ascending; tied magnitudes (exactly equal doubles) get
// the average of the ranks they span.   W+ = Σ_{d_i > 0} rank_i.
//
// Two-sided p-value:
//  * exact, when n ≤ 25 and no magnitudes tie: under H0 each sign is ± with
//    probability 1/2 independently, so P(W+ = s) = c_n(s) / 2ⁿ with c_n(s) the
//    number of subsets of {1…n} summing to s (dynamic programming over ranks:
//    c_k(s) = c_{k−1}(s) + c_{k−1}(s − k)), and
//      p = min(1, 2·min(P(W+ ≤ w), P(W+ ≥ w)));
//  * otherwise the normal approximation, with tie correction and a continuity
//    correction of 0.5:
//      μ = n(n+1)/4,  σ² = n(n+1)(2n+1)/24 − Σ_groups (t³ − t)/48,
//      z = max(|W+ − μ| − 0.5, 0) / σ,  p = 2·(1 − Φ(z))   (Boost.Math normal).
// n = 0 (no data, or every difference zero) gives w_plus = 0, p = 1, exact.
//
// Inputs must be finite (NaNs are dropped by the caller).
#pragma once

#include <cstdint>
#include <vector>

namespace salsa::harness::stats {

inline constexpr int kExactSignedRankMaxN = 25;

struct SignedRankResult {
  int n = 0;             // non-zero differences
  double w_plus = 0.0;   // sum of the ranks of the positive differences
  double p_value = 1.0;  // two-sided
  bool exact = true;     // false: normal approximation
};

SignedRankResult SignedRankTest(const std::vector<double>& differences);
// The same on d_i = candidate_i − base_i; std::invalid_argument unless the
// sizes are equal.
SignedRankResult SignedRankTest(const std::vector<double>& base,
                                const std::vector<double>& candidate);

// c_n(s) for s = 0 … n(n+1)/2: the null distribution of W+ times 2ⁿ.
// Throws std::invalid_argument unless 0 ≤ n ≤ 62.
std::vector<std::uint64_t> SignedRankNullCounts(int n);

}  // namespace salsa::harness::stats
