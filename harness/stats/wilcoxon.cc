#include "harness/stats/wilcoxon.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace salsa::harness::stats {
namespace {

double ExactTwoSidedP(int n, double w_plus) {
  const std::vector<std::uint64_t> counts = SignedRankNullCounts(n);
  const auto w = static_cast<std::size_t>(std::llround(w_plus));
  const std::uint64_t at_most =
      std::accumulate(counts.begin(), counts.begin() + w + 1, std::uint64_t{0});
  const std::uint64_t at_least =
      std::accumulate(counts.begin() + w, counts.end(), std::uint64_t{0});
  const double total = std::ldexp(1.0, n);
  return std::min(1.0, 2.0 * static_cast<double>(std::min(at_most, at_least)) / total);
}

}  // namespace

std::vector<std::uint64_t> SignedRankNullCounts(int n) {
  if (n < 0 || n > 62) throw std::invalid_argument("SignedRankNullCounts: need 0 <= n <= 62");
  const std::size_t max_sum = static_cast<std::size_t>(n) * (n + 1) / 2;
  std::vector<std::uint64_t> counts(max_sum + 1, 0);
  counts[0] = 1;
  for (std::size_t k = 1; k <= static_cast<std::size_t>(n); ++k) {
    const std::size_t top = k * (k + 1) / 2;
    for (std::size_t s = top; s >= k; --s) counts[s] += counts[s - k];  // descending: 0/1 use of k
  }
  return counts;
}

SignedRankResult SignedRankTest(const std::vector<double>& differences) {
  std::vector<double> d;
  d.reserve(differences.size());
  for (double x : differences) {
    if (x != 0.0) d.push_back(x);
  }
  SignedRankResult r;
  r.n = static_cast<int>(d.size());
  if (d.empty()) return r;

  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  double tie_term = 0.0;  // Σ (t³ − t)
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && std::abs(d[order[j]]) == std::abs(d[order[i]])) ++j;
    const double rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;  // ranks i+1…j
    for (std::size_t k = i; k < j; ++k) {
      if (d[order[k]] > 0.0) r.w_plus += rank;
    }
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }

  const double n = r.n;
  r.exact = r.n <= kExactSignedRankMaxN && tie_term == 0.0;
  if (r.exact) {
    r.p_value = ExactTwoSidedP(r.n, r.w_plus);
    return r;
  }
  const double mu = n * (n + 1.0) / 4.0;
  const double sigma = std::sqrt(n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0);
  const double z = std::max(std::abs(r.w_plus - mu) - 0.5, 0.0) / sigma;
  r.p_value =
      std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), z)));
  return r;
}

SignedRankResult SignedRankTest(const std::vector<double>& base,
                                const std::vector<double>& candidate) {
  if (base.size() != candidate.size()) {
    throw std::invalid_argument("SignedRankTest: base and candidate differ in size");
  }
  std::vector<double> d(base.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = candidate[i] - base[i];
  return SignedRankTest(d);
}

}  // namespace salsa::harness::stats
