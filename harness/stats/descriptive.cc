#include "harness/stats/descriptive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace salsa::harness::stats {
namespace {

void RequireProbability(double q) {
  if (!(q >= 0.0 && q <= 1.0)) {
    throw std::invalid_argument("Quantile: q must lie in [0, 1], got " + std::to_string(q));
  }
}

}  // namespace

double QuantileOfSorted(const std::vector<double>& sorted, double q) {
  RequireProbability(q);
  if (sorted.empty()) return Summary::kNaN;
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const auto j = static_cast<std::size_t>(std::floor(h));
  if (j + 1 >= sorted.size()) return sorted.back();
  // a + f·(b − a): exact when a == b, and monotone in q.
  return sorted[j] + (h - static_cast<double>(j)) * (sorted[j + 1] - sorted[j]);
}

double Quantile(std::vector<double> values, double q) {
  RequireProbability(q);
  std::sort(values.begin(), values.end());
  return QuantileOfSorted(values, q);
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return Summary::kNaN;
  double mean = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    mean += (values[i] - mean) / static_cast<double>(i + 1);
  }
  return mean;
}

double Median(std::vector<double> values) {
  return Quantile(std::move(values), 0.5);
}

Summary Summarise(std::vector<double> values) {
  Summary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.n = static_cast<int>(values.size());
  // Welford: mean and the sum of squared deviations in one stable pass.
  double mean = 0.0;
  double m2 = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double delta = values[i] - mean;
    mean += delta / static_cast<double>(i + 1);
    m2 += delta * (values[i] - mean);
  }
  s.mean = mean;
  if (s.n >= 2) s.sd = std::sqrt(m2 / static_cast<double>(s.n - 1));
  s.median = QuantileOfSorted(values, 0.5);
  s.p10 = QuantileOfSorted(values, 0.1);
  s.p90 = QuantileOfSorted(values, 0.9);
  s.min = values.front();
  s.max = values.back();
  return s;
}

}  // namespace salsa::harness::stats
