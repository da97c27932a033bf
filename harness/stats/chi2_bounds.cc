#include "harness/stats/chi2_bounds.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <stdexcept>

namespace salsa::harness::stats {

Interval AneesBounds(int dof, int runs, double confidence) {
  RequireConfidence(confidence, "AneesBounds");
  if (dof < 1 || runs < 1) throw std::invalid_argument("AneesBounds: need dof >= 1 and runs >= 1");
  const double k = static_cast<double>(dof) * static_cast<double>(runs);
  const boost::math::chi_squared chi2(k);
  const double r = runs;
  return {boost::math::quantile(chi2, (1.0 - confidence) / 2.0) / r,
          boost::math::quantile(chi2, (1.0 + confidence) / 2.0) / r};
}

}  // namespace salsa::harness::stats
