// Central-difference Jacobians for the SLAM model tests.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/geometry/angles.h"

namespace salsa::slam::testing {

// d f / d x at x0 by central differences with step `step`; the output rows in
// `angle_rows` are wrapped (a heading difference across +-pi stays small).
inline Eigen::MatrixXd NumericJacobian(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& x0,
    const std::vector<int>& angle_rows, double step = 1e-6) {
  const Eigen::VectorXd y0 = f(x0);
  Eigen::MatrixXd J(y0.size(), x0.size());
  for (Eigen::Index c = 0; c < x0.size(); ++c) {
    Eigen::VectorXd xp = x0, xm = x0;
    xp(c) += step;
    xm(c) -= step;
    Eigen::VectorXd d = f(xp) - f(xm);
    for (int r : angle_rows) d(r) = geometry::WrapAngle(d(r));
    J.col(c) = d / (2 * step);
  }
  return J;
}

}  // namespace salsa::slam::testing
