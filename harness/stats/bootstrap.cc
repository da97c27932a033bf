#include "harness/stats/bootstrap.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "harness/stats/descriptive.h"
#include "harness/stats/random_index.h"

namespace salsa::harness::stats {

Interval BootstrapCi(const std::vector<double>& values, const Statistic& statistic,
                     double confidence, int resamples, std::uint64_t seed) {
  RequireConfidence(confidence, "BootstrapCi");
  if (resamples < 1) throw std::invalid_argument("BootstrapCi: resamples must be >= 1");
  if (!statistic) throw std::invalid_argument("BootstrapCi: no statistic given");
  if (values.empty()) return {};

  std::mt19937_64 rng(seed);
  std::vector<double> resample(values.size());
  std::vector<double> replicates;
  replicates.reserve(static_cast<std::size_t>(resamples));
  for (int b = 0; b < resamples; ++b) {
    for (double& x : resample) x = values[UniformIndex(rng, values.size())];
    replicates.push_back(statistic(resample));
  }
  std::sort(replicates.begin(), replicates.end());
  const double alpha = 1.0 - confidence;
  return {QuantileOfSorted(replicates, alpha / 2.0),
          QuantileOfSorted(replicates, 1.0 - alpha / 2.0)};
}

Interval BootstrapMeanCi(const std::vector<double>& values, double confidence, int resamples,
                         std::uint64_t seed) {
  return BootstrapCi(values, Mean, confidence, resamples, seed);
}

Interval BootstrapMedianCi(const std::vector<double>& values, double confidence, int resamples,
                           std::uint64_t seed) {
  // The resample buffer is rewritten each replicate, so sorting a copy is needed.
  return BootstrapCi(
      values, [](const std::vector<double>& r) { return Median(r); }, confidence, resamples, seed);
}

namespace {

// The type-7 median of v, reordering v: nth_element instead of a sort, with
// the same interpolation as QuantileOfSorted (so the same bits).
double MedianInPlace(std::vector<double>& v) {
  const double h = static_cast<double>(v.size() - 1) * 0.5;
  const auto j = static_cast<std::size_t>(h);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(j), v.end());
  const double a = v[j];
  if (j + 1 >= v.size()) return a;
  const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(j + 1), v.end());
  return a + (h - static_cast<double>(j)) * (b - a);
}

Interval PercentileInterval(std::vector<double>& replicates, double confidence) {
  std::sort(replicates.begin(), replicates.end());
  const double alpha = 1.0 - confidence;
  return {QuantileOfSorted(replicates, alpha / 2.0),
          QuantileOfSorted(replicates, 1.0 - alpha / 2.0)};
}

}  // namespace

BootstrapIndices::BootstrapIndices(std::size_t n, int resamples, std::uint64_t seed)
    : n_(n), resamples_(resamples) {
  if (resamples < 1) throw std::invalid_argument("BootstrapIndices: resamples must be >= 1");
  if (n > UINT32_MAX) throw std::invalid_argument("BootstrapIndices: too many values");
  std::mt19937_64 rng(seed);
  idx_.resize(n * static_cast<std::size_t>(resamples));
  for (auto& i : idx_) i = static_cast<std::uint32_t>(UniformIndex(rng, n));
}

MeanMedianCi BootstrapMeanMedianCi(const std::vector<double>& values, const BootstrapIndices& draws,
                                   double confidence) {
  RequireConfidence(confidence, "BootstrapMeanMedianCi");
  if (draws.n() != values.size())
    throw std::invalid_argument("BootstrapMeanMedianCi: draws are for another n");
  if (values.empty()) return {};
  const std::size_t n = values.size();
  std::vector<double> resample(n), means, medians;
  means.reserve(static_cast<std::size_t>(draws.resamples()));
  medians.reserve(static_cast<std::size_t>(draws.resamples()));
  for (int b = 0; b < draws.resamples(); ++b) {
    const std::uint32_t* row = draws.Row(b);
    const double x0 = values[row[0]];
    double shifted = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      resample[i] = values[row[i]];
      shifted += resample[i] - x0;
    }
    means.push_back(x0 + shifted / static_cast<double>(n));
    medians.push_back(MedianInPlace(resample));
  }
  return {PercentileInterval(means, confidence), PercentileInterval(medians, confidence)};
}

MeanMedianCi BootstrapMeanMedianCi(const std::vector<double>& values, double confidence,
                                   int resamples, std::uint64_t seed) {
  RequireConfidence(confidence, "BootstrapMeanMedianCi");
  if (resamples < 1) throw std::invalid_argument("BootstrapMeanMedianCi: resamples must be >= 1");
  if (values.empty()) return {};
  return BootstrapMeanMedianCi(values, BootstrapIndices(values.size(), resamples, seed),
                               confidence);
}

}  // namespace salsa::harness::stats
