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

}  // namespace salsa::harness::stats
