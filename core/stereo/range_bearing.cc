#include "core/stereo/range_bearing.h"

#include <cassert>
#include <cmath>

namespace salsa::stereo {

Eigen::Vector2d RangeBearingOfPoint(const Eigen::Vector2d& p) {
  return {std::hypot(p.x(), p.y()), std::atan2(p.y(), p.x())};
}

Eigen::Matrix2d JacobianRangeBearingWrtXy(const Eigen::Vector2d& p) {
  const double r2 = p.squaredNorm();
  assert(r2 > 0.0);
  const double r = std::sqrt(r2);
  Eigen::Matrix2d J;
  J << p.x() / r, p.y() / r, -p.y() / r2, p.x() / r2;
  return J;
}

}  // namespace salsa::stereo
