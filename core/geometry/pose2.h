// Pose2: a planar rigid transform (x, y, theta), theta counter-clockwise from +x.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "core/geometry/angles.h"

namespace salsa::geometry {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;

  Eigen::Vector2d translation() const { return {x_m, y_m}; }

  // this ∘ other: other expressed in this pose's frame, mapped to the parent frame.
  Pose2 Compose(const Pose2& other) const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    return {x_m + c * other.x_m - s * other.y_m, y_m + s * other.x_m + c * other.y_m,
            WrapAngle(theta_rad + other.theta_rad)};
  }

  Pose2 Inverse() const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    return {-c * x_m - s * y_m, s * x_m - c * y_m, WrapAngle(-theta_rad)};
  }

  // Maps a point from this pose's frame to the parent frame.
  Eigen::Vector2d Transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    return {x_m + c * p.x() - s * p.y(), y_m + s * p.x() + c * p.y()};
  }

  // Maps a point from the parent frame into this pose's frame.
  Eigen::Vector2d InverseTransform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta_rad), s = std::sin(theta_rad);
    const double dx = p.x() - x_m, dy = p.y() - y_m;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
};

}  // namespace salsa::geometry
