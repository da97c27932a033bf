#include "core/slam/keypoint_anchor.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/geometry/angles.h"
#include "core/median.h"

namespace salsa::slam {
namespace {

Eigen::Matrix2d Rotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

}  // namespace

std::vector<Eigen::Vector2d> RowOffsets(const stereo::Observation& o, double heading_rad) {
  return RowOffsets(o, PointOf({o.range_m, o.bearing_rad}), heading_rad);
}

Eigen::Vector2d RangeBearingOf(const Eigen::Vector2d& p) {
  return {p.norm(), std::atan2(p.y(), p.x())};
}

Eigen::Vector2d PointOf(const Eigen::Vector2d& z) {
  return {z(0) * std::cos(z(1)), z(0) * std::sin(z(1))};
}

std::vector<Eigen::Vector2d> RowOffsets(const stereo::Observation& o, const Eigen::Vector2d& p,
                                        double heading_rad) {
  std::vector<Eigen::Vector2d> out;
  if (o.row_points_robot_m.empty()) return out;
  assert(static_cast<int>(o.row_points_robot_m.size()) == o.descriptors.rows);
  const Eigen::Matrix2d R = Rotation(heading_rad);
  out.reserve(o.row_points_robot_m.size());
  for (const Eigen::Vector2d& q : o.row_points_robot_m) out.push_back(R * (q - p));
  return out;
}

std::optional<Eigen::Vector2d> AnchoredPoint(const stereo::Observation& o,
                                             const std::vector<int>& landmark_row,
                                             const std::vector<Eigen::Vector2d>& offsets,
                                             double heading_rad, int min_pairs) {
  if (o.row_points_robot_m.empty() || offsets.empty()) return std::nullopt;
  assert(landmark_row.size() == o.row_points_robot_m.size());
  const Eigen::Matrix2d Rt = Rotation(heading_rad).transpose();
  std::vector<double> xs, ys;
  for (size_t k = 0; k < landmark_row.size(); ++k) {
    const int l = landmark_row[k];
    if (l < 0) continue;
    assert(l < static_cast<int>(offsets.size()));
    const Eigen::Vector2d a = o.row_points_robot_m[k] - Rt * offsets[l];
    xs.push_back(a.x());
    ys.push_back(a.y());
  }
  if (static_cast<int>(xs.size()) < std::max(min_pairs, 1)) return std::nullopt;
  return Eigen::Vector2d(core::Median(xs), core::Median(ys));
}

double AnchorDisagreementChi2(const stereo::Observation& o, const Eigen::Vector2d& a) {
  const Eigen::Vector2d dz(o.range_m - a.norm(),
                           geometry::WrapAngle(o.bearing_rad - std::atan2(a.y(), a.x())));
  return dz.dot(o.covariance.llt().solve(dz));
}

}  // namespace salsa::slam
