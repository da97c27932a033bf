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
  const std::optional<Anchor> a = AnchorOf(o, landmark_row, offsets, heading_rad, min_pairs);
  if (!a) return std::nullopt;
  return a->point_robot_m;
}

Eigen::Matrix2d AnchoredCovariance(const Anchor& anchor, const Eigen::Matrix2d& observation_cov,
                                   double scale, bool from_spread) {
  if (!from_spread) return scale * observation_cov;
  if (anchor.pairs < 3) return observation_cov;
  const Eigen::Vector2d& p = anchor.point_robot_m;
  const double r2 = p.squaredNorm();
  const double r = std::sqrt(r2);
  Eigen::Matrix2d J;
  J << p.x() / r, p.y() / r, -p.y() / r2, p.x() / r2;
  const Eigen::Matrix2d median_cov = core::MedianVarianceFactor(anchor.pairs) * anchor.spread_m2;
  return scale * observation_cov + J * median_cov * J.transpose();
}

std::optional<Anchor> AnchorOf(const stereo::Observation& o, const std::vector<int>& landmark_row,
                               const std::vector<Eigen::Vector2d>& offsets, double heading_rad,
                               int min_pairs) {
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
  const int n = static_cast<int>(xs.size());
  if (n < std::max(min_pairs, 1)) return std::nullopt;
  Anchor a;
  a.pairs = n;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int k = 0; k < n; ++k) mean += Eigen::Vector2d(xs[k], ys[k]);
  mean /= n;
  if (n > 1) {
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d d = Eigen::Vector2d(xs[k], ys[k]) - mean;
      a.spread_m2 += d * d.transpose();
    }
    a.spread_m2 /= (n - 1);
  }
  a.point_robot_m = Eigen::Vector2d(core::Median(xs), core::Median(ys));  // reorders xs, ys
  return a;
}

double AnchorDisagreementChi2(const stereo::Observation& o, const Eigen::Vector2d& a) {
  const Eigen::Vector2d dz(o.range_m - a.norm(),
                           geometry::WrapAngle(o.bearing_rad - std::atan2(a.y(), a.x())));
  return dz.dot(o.covariance.llt().solve(dz));
}

}  // namespace salsa::slam
