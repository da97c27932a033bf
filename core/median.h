// Medians of a sample, reordering it in place (std::nth_element, O(n)).
#pragma once

#include <algorithm>
#include <cassert>
#include <numbers>
#include <vector>

namespace salsa::core {

// The median; the mean of the two middle values for an even size. Asserts non-empty.
inline double Median(std::vector<double>& v) {
  assert(!v.empty());
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + mid));
}

// The upper of the two middle values for an even size (the median for an odd one).
inline double UpperMedian(std::vector<double>& v) {
  assert(!v.empty());
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

// The variance of the median of n independent Gaussian samples over the variance
// of one, for large n: π / (2 n) (the median's efficiency against the mean, 2/π).
inline double MedianVarianceFactor(int n) {
  assert(n > 0);
  return std::numbers::pi / (2.0 * n);
}

}  // namespace salsa::core
