#include "harness/stats/proportion.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <stdexcept>

namespace salsa::harness::stats {

Interval WilsonInterval(int successes, int trials, double confidence) {
  RequireConfidence(confidence, "WilsonInterval");
  if (trials < 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("WilsonInterval: need 0 <= successes <= trials");
  }
  if (trials == 0) return {};
  const double z = boost::math::quantile(boost::math::normal(), (1.0 + confidence) / 2.0);
  const double n = trials;
  const double p = successes / n;
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n));
  Interval ci{std::clamp(centre - half, 0.0, 1.0), std::clamp(centre + half, 0.0, 1.0)};
  if (successes == 0) ci.lo = 0.0;
  if (successes == trials) ci.hi = 1.0;
  return ci;
}

}  // namespace salsa::harness::stats
