// Percentile-bootstrap confidence intervals (Efron & Tibshirani 1993, §13.3).
//
// For B = `resamples` replicates b = 1…B: draw n indices uniformly with
// replacement (UniformIndex on std::mt19937_64 seeded with `seed`, in order),
// and evaluate the statistic on that resample: θ*_b. With α = 1 − confidence,
//   CI = [ Q(θ*, α/2), Q(θ*, 1 − α/2) ]
// where Q is the type-7 quantile of descriptive.h. The result is a pure
// function of (values, confidence, resamples, seed): bit-identical on every
// machine for the same seed.
//
// Inputs must be finite (NaNs are dropped by the caller). An empty input gives
// [NaN, NaN]; one value, or a constant input, gives [v, v] for the mean and the
// median. Throws std::invalid_argument unless 0 < confidence < 1 and
// resamples ≥ 1.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "harness/stats/interval.h"

namespace salsa::harness::stats {

inline constexpr std::uint64_t kDefaultBootstrapSeed = 20261215;
inline constexpr int kDefaultResamples = 2000;

// A statistic of one resample (the same size as the input, never empty).
using Statistic = std::function<double(const std::vector<double>&)>;

Interval BootstrapCi(const std::vector<double>& values, const Statistic& statistic,
                     double confidence = 0.95, int resamples = kDefaultResamples,
                     std::uint64_t seed = kDefaultBootstrapSeed);

// BootstrapCi with the mean (Welford, descriptive.h's Mean).
Interval BootstrapMeanCi(const std::vector<double>& values, double confidence = 0.95,
                         int resamples = kDefaultResamples,
                         std::uint64_t seed = kDefaultBootstrapSeed);

// BootstrapCi with the type-7 median.
Interval BootstrapMedianCi(const std::vector<double>& values, double confidence = 0.95,
                           int resamples = kDefaultResamples,
                           std::uint64_t seed = kDefaultBootstrapSeed);

// The index draws of B resamples of n values, as BootstrapCi makes them for a
// seed (row b holds the b-th resample's n indices, in order), kept so that
// many statistics of the same n share one set of draws: every metric of a
// sweep variant has the same n and the same seed, so drawing once changes no
// result and saves the draws.
class BootstrapIndices {
 public:
  BootstrapIndices(std::size_t n, int resamples = kDefaultResamples,
                   std::uint64_t seed = kDefaultBootstrapSeed);
  std::size_t n() const { return n_; }
  int resamples() const { return resamples_; }
  const std::uint32_t* Row(int b) const { return idx_.data() + static_cast<std::size_t>(b) * n_; }

 private:
  std::size_t n_;
  int resamples_;
  std::vector<std::uint32_t> idx_;
};

// Both intervals from one set of resamples. The median interval equals
// BootstrapMedianCi's with the same seed, bit for bit (a selection instead of
// a sort, the same interpolation). The mean of a resample is computed as
// x_0 + Σ (x_i − x_0) / n (x_0 its first value): exact for a constant input,
// and equal to BootstrapMeanCi's Welford mean up to rounding (~1e-15
// relative), at a fraction of its cost. `draws.n()` must equal values.size()
// (std::invalid_argument otherwise).
struct MeanMedianCi {
  Interval mean;
  Interval median;
};
MeanMedianCi BootstrapMeanMedianCi(const std::vector<double>& values, const BootstrapIndices& draws,
                                   double confidence = 0.95);
MeanMedianCi BootstrapMeanMedianCi(const std::vector<double>& values, double confidence = 0.95,
                                   int resamples = kDefaultResamples,
                                   std::uint64_t seed = kDefaultBootstrapSeed);

}  // namespace salsa::harness::stats
