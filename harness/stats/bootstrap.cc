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

}  // namespace salsa::harness::stats
