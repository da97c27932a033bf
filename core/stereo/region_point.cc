#include "core/stereo/region_point.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/median.h"
namespace salsa::stereo {
namespace {

// Calls fn(u, v) for every pixel of the region (the whole bbox without a mask).
template <typename Fn>
void ForEachRegionPixel(const FeatureKeypoints& f, Fn fn) {
  assert(f.mask.empty() ||
         (f.mask.type() == CV_8U && f.mask.rows == f.bbox.height && f.mask.cols == f.bbox.width));
  for (int r = 0; r < f.bbox.height; ++r) {
    const unsigned char* row = f.mask.empty() ? nullptr : f.mask.ptr<unsigned char>(r);
    for (int c = 0; c < f.bbox.width; ++c) {
      if (row && row[c] == 0) continue;
      fn(static_cast<double>(f.bbox.x + c), static_cast<double>(f.bbox.y + r));
    }
  }
}

// Least squares d = a + b·u + c·v on the selected points, in coordinates centred
// and scaled by their spread so the conditioning test is unit-free.
std::optional<DisparityPlane> FitSelected(const std::vector<Eigen::Vector3d>& uvds,
                                          const std::vector<char>& use) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int n = 0;
  for (size_t i = 0; i < uvds.size(); ++i)
    if (use[i]) mean += uvds[i].head<2>(), ++n;
  if (n < 3) return std::nullopt;
  mean /= n;
  double scale = 0.0;
  for (size_t i = 0; i < uvds.size(); ++i)
    if (use[i]) scale += (uvds[i].head<2>() - mean).squaredNorm();
  scale = std::sqrt(scale / n);
  if (!(scale > 0.0)) return std::nullopt;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < uvds.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector3d row(1.0, (uvds[i].x() - mean.x()) / scale,
                              (uvds[i].y() - mean.y()) / scale);
    A += row * row.transpose();
    rhs += row * uvds[i].z();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(A);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(2) > 1e-6 * s(0))) return std::nullopt;
  const Eigen::Vector3d k = A.ldlt().solve(rhs);
  DisparityPlane p;
  p.b = k(1) / scale;
  p.c = k(2) / scale;
  p.a = k(0) - p.b * mean.x() - p.c * mean.y();
  return p;
}

}  // namespace

std::optional<Eigen::Vector2d> RegionPixelCentroid(const FeatureKeypoints& f) {
  if (f.bbox.empty()) return std::nullopt;
  double su = 0.0, sv = 0.0;
  long n = 0;
  ForEachRegionPixel(f, [&](double u, double v) { su += u, sv += v, ++n; });
  if (n == 0) return std::nullopt;
  return Eigen::Vector2d(su / n, sv / n);
}

std::optional<Eigen::Vector2d> RegionRayCentroid(const FeatureKeypoints& f, const StereoRig& rig) {
  if (f.bbox.empty()) return std::nullopt;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long n = 0;
  ForEachRegionPixel(f, [&](double u, double v) {
    const Eigen::Vector3d ray((u - rig.cx) / rig.fx, (v - rig.cy) / rig.fy, 1.0);
    const double n2 = ray.squaredNorm();
    sum += ray / (n2 * n2);  // unit ray ray/|ray| × solid angle ∝ 1/|ray|³
    ++n;
  });
  if (n == 0) return std::nullopt;
  return Eigen::Vector2d(rig.cx + rig.fx * sum.x() / sum.z(), rig.cy + rig.fy * sum.y() / sum.z());
}

std::optional<DisparityPlane> FitDisparityPlane(const std::vector<Eigen::Vector3d>& uvds,
                                                int min_inliers, double min_bound_px) {
  assert(min_inliers >= 3);
  if (static_cast<int>(uvds.size()) < min_inliers) return std::nullopt;
  std::vector<char> use(uvds.size(), 1);
  std::optional<DisparityPlane> plane = FitSelected(uvds, use);
  for (int round = 0; round < 2 && plane; ++round) {
    std::vector<double> abs_res(uvds.size());
    for (size_t i = 0; i < uvds.size(); ++i)
      abs_res[i] = std::abs(uvds[i].z() - plane->At(uvds[i].x(), uvds[i].y()));
    std::vector<double> sorted = abs_res;  // UpperMedian reorders; abs_res stays indexed by match
    const double bound = std::max(min_bound_px, 3.0 * 1.4826 * core::UpperMedian(sorted));
    int kept = 0;
    for (size_t i = 0; i < uvds.size(); ++i) kept += (use[i] = abs_res[i] <= bound);
    if (kept < min_inliers) return std::nullopt;
    plane = FitSelected(uvds, use);
    if (!plane) return std::nullopt;
    plane->inliers = kept;
    double ss = 0.0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < uvds.size(); ++i) {
      if (!use[i]) continue;
      ss += std::pow(uvds[i].z() - plane->At(uvds[i].x(), uvds[i].y()), 2);
      mean += uvds[i].head<2>();
    }
    plane->rms_px = std::sqrt(ss / kept);
    // var(b, c) = s² (Σ x xᵀ)⁻¹ over the centred (u, v) of the inliers, s² = ss / (n - 3).
    mean /= kept;
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (size_t i = 0; i < uvds.size(); ++i) {
      if (!use[i]) continue;
      const Eigen::Vector2d x = uvds[i].head<2>() - mean;
      scatter += x * x.transpose();
    }
    const double det = scatter.determinant();
    const double s2 = kept > 3 ? ss / (kept - 3) : 0.0;
    plane->c_sigma = det > 0.0 ? std::sqrt(s2 * scatter(0, 0) / det) : 0.0;
  }
  return plane;
}

std::optional<Eigen::Vector3d> DisparityPlaneNormal(const DisparityPlane& plane,
                                                    const StereoRig& rig) {
  Eigen::Vector3d n(plane.b * rig.fx, plane.c * rig.fy,
                    plane.a + plane.b * rig.cx + plane.c * rig.cy);
  const double norm = n.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return std::nullopt;
  n /= norm;
  // d > 0 in front of the camera means ρ > 0 with n·X = ρ: n points away from
  // the camera; flip it to face the camera.
  return Eigen::Vector3d(-n);
}

std::optional<Eigen::Vector3d> RegionPlaneCentroid(const FeatureKeypoints& f, const StereoRig& rig,
                                                   const DisparityPlane& plane,
                                                   double min_disparity_px) {
  if (f.bbox.empty()) return std::nullopt;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weight = 0.0;
  bool ok = true;
  ForEachRegionPixel(f, [&](double u, double v) {
    const double d = plane.At(u, v);
    if (!(d >= min_disparity_px)) {
      ok = false;
      return;
    }
    const double Z = rig.fx * rig.baseline_m / d;
    const double w = Z * Z * Z;  // the pixel's area on the plane
    sum += w * Eigen::Vector3d((u - rig.cx) / rig.fx * Z, (v - rig.cy) / rig.fy * Z, Z);
    weight += w;
  });
  if (!ok || !(weight > 0.0)) return std::nullopt;
  return Eigen::Vector3d(sum / weight);
}

}  // namespace salsa::stereo
