#include "tests/harness/stats/stats_test_util.h"

#include <cmath>
#include <numbers>

namespace salsa::harness::stats::testing {

std::vector<double> SeededNormals(int n, double mean, double sd, std::mt19937_64& rng) {
  // u in (0, 1]: never 0, so log(u) is finite.
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53; };
  std::vector<double> out;
  out.reserve(n);
  while (static_cast<int>(out.size()) < n) {
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double theta = 2.0 * std::numbers::pi * uniform();
    out.push_back(mean + sd * r * std::cos(theta));
    if (static_cast<int>(out.size()) < n) out.push_back(mean + sd * r * std::sin(theta));
  }
  return out;
}

}  // namespace salsa::harness::stats::testing
