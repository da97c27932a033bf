// Descriptive statistics of one metric over the trials of a sweep.
//
// Inputs must be finite: a NaN (a metric undefined for a trial) is dropped by
// the caller before it gets here. An empty input gives n = 0 and NaN fields.
//
//   mean   = (1/n) Σ x_i            (computed by Welford's running update, so a
//                                    constant input gives exactly that constant)
//   sd     = sqrt( Σ (x_i − mean)² / (n − 1) )   sample sd; NaN for n < 2
//   median = Quantile(x, 0.5), p10 = Quantile(x, 0.1), p90 = Quantile(x, 0.9)
//
// Quantile: linear interpolation between order statistics (Hyndman & Fan type
// 7; R's default, numpy's default "linear", Python's statistics.quantiles with
// method="inclusive"). With the sorted values x_(0) ≤ … ≤ x_(n−1):
//   h = (n − 1)·q,  j = ⌊h⌋,  Q(q) = x_(j) + (h − j)·(x_(j+1) − x_(j))
// (Q(1) = x_(n−1)). q must lie in [0, 1] (std::invalid_argument otherwise).
#pragma once

#include <limits>
#include <vector>

namespace salsa::harness::stats {

struct Summary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int n = 0;
  double mean = kNaN;
  double sd = kNaN;  // sample (n − 1); NaN for n < 2
  double median = kNaN;
  double p10 = kNaN;
  double p90 = kNaN;
  double min = kNaN;
  double max = kNaN;
};

// By value: the copy is sorted (pass an rvalue to avoid it).
Summary Summarise(std::vector<double> values);

// Type-7 quantile (see above); NaN for an empty input.
double Quantile(std::vector<double> values, double q);
// The same on values already sorted ascending (not checked).
double QuantileOfSorted(const std::vector<double>& sorted, double q);

// Arithmetic mean (Welford); NaN for an empty input.
double Mean(const std::vector<double>& values);
// Quantile(values, 0.5); NaN for an empty input.
double Median(std::vector<double> values);

}  // namespace salsa::harness::stats
