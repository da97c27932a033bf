#include "core/stereo/measurement_covariance.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/geometry/angles.h"
#include "core/stereo/range_bearing.h"
#include "core/stereo/triangulation.h"

namespace salsa::stereo {
namespace {

// A rig mounted ahead of the robot origin, to the side, and pitched 5° down.
StereoRig TiltedRig() {
  StereoRig rig;
  rig.fx = 520.0;
  rig.fy = 510.0;
  rig.cx = 318.0;
  rig.cy = 242.0;
  rig.baseline_m = 0.1;
  const Eigen::Matrix3d pitch =
      Eigen::AngleAxisd(geometry::DegToRad(5.0), Eigen::Vector3d::UnitY()).toRotationMatrix();
  rig.T_robot_left_camera.linear() = pitch * ForwardLookingRotation();
  rig.T_robot_left_camera.translation() = Eigen::Vector3d(0.15, 0.05, 0.4);
  return rig;
}

template <int Rows, typename F>
Eigen::Matrix<double, Rows, 3> NumericJacobian(F f, const Eigen::Vector3d& x) {
  Eigen::Matrix<double, Rows, 3> J;
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[k]));
    Eigen::Vector3d a = x, b = x;
    a[k] += h;
    b[k] -= h;
    J.col(k) = (f(a) - f(b)) / (2.0 * h);
  }
  return J;
}

TEST(Triangulation, ProjectingATriangulatedPixelRoundTrips) {
  const StereoRig rig = TiltedRig();
  const Eigen::Vector3d uvd(400.0, 200.0, 17.5);
  EXPECT_TRUE(ProjectToUvd(rig, TriangulatePixel(rig, uvd)).isApprox(uvd, 1e-12));
  const Eigen::Vector3d p = TriangulatePixel(rig, uvd);
  EXPECT_NEAR(p.z(), rig.fx * rig.baseline_m / 17.5, 1e-12);  // Z = f·B/d
  EXPECT_NEAR(p.x(), (400.0 - rig.cx) * p.z() / rig.fx, 1e-12);
}

TEST(Triangulation, JacobianMatchesNumeric) {
  const StereoRig rig = TiltedRig();
  for (const Eigen::Vector3d& uvd : {Eigen::Vector3d(400, 200, 17.5), Eigen::Vector3d(20, 470, 4.0),
                                     Eigen::Vector3d(318, 242, 80.0)}) {
    const auto numeric =
        NumericJacobian<3>([&](const Eigen::Vector3d& x) { return TriangulatePixel(rig, x); }, uvd);
    EXPECT_LT((JacobianPointWrtUvd(rig, uvd) - numeric).norm(), 1e-6 * numeric.norm());
  }
  // σ_Z = Z²·σ_d/(f·B): the depth row of the Jacobian.
  const Eigen::Vector3d uvd(300, 240, 10.0);
  const double Z = TriangulatePixel(rig, uvd).z();
  EXPECT_NEAR(JacobianPointWrtUvd(rig, uvd)(2, 2), -Z * Z / (rig.fx * rig.baseline_m), 1e-12);
}

TEST(RangeBearing, JacobianMatchesNumeric) {
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(3, 1), Eigen::Vector2d(-0.5, 2), Eigen::Vector2d(0.2, -4)}) {
    Eigen::Matrix2d numeric;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d a = p, b = p;
      a[k] += 1e-6;
      b[k] -= 1e-6;
      numeric.col(k) = (RangeBearingOfPoint(a) - RangeBearingOfPoint(b)) / 2e-6;
    }
    EXPECT_LT((JacobianRangeBearingWrtXy(p) - numeric).norm(), 1e-7);
  }
}

TEST(RangeBearing, PointToTheLeftHasPositiveBearing) {
  EXPECT_GT(RangeBearingOfPoint({2.0, 0.5}).y(), 0.0);
  EXPECT_LT(RangeBearingOfPoint({2.0, -0.5}).y(), 0.0);
  EXPECT_NEAR(RangeBearingOfPoint({3.0, 4.0}).x(), 5.0, 1e-12);
}

TEST(MeasurementCovariance, FullJacobianMatchesNumeric) {
  const StereoRig rig = TiltedRig();
  for (const Eigen::Vector3d& uvd : {Eigen::Vector3d(400, 200, 17.5), Eigen::Vector3d(60, 300, 6.0),
                                     Eigen::Vector3d(600, 100, 40.0)}) {
    const auto numeric = NumericJacobian<2>(
        [&](const Eigen::Vector3d& x) { return RangeBearingOfUvd(rig, x); }, uvd);
    const Eigen::Matrix<double, 2, 3> J = JacobianRangeBearingWrtUvd(rig, uvd);
    EXPECT_LT((J - numeric).norm(), 1e-6 * numeric.norm()) << J << "\n" << numeric;
  }
}

TEST(MeasurementCovariance, IsTheFullJacobianPropagationOfPixelAndDisparityNoise) {
  const StereoRig rig = TiltedRig();
  StereoOptions o;
  o.range_sigma_floor_m = 0.0;
  o.bearing_sigma_floor_rad = 0.0;
  o.pixel_sigma_px = 0.7;
  o.disparity_sigma_px = 0.4;
  const Eigen::Vector3d uvd(420, 230, 12.0);
  const Eigen::Matrix2d C =
      RangeBearingCovariance(rig, o, TriangulatePixel(rig, uvd), 5, Eigen::Vector3d::Zero());
  const Eigen::Matrix<double, 2, 3> J = JacobianRangeBearingWrtUvd(rig, uvd);
  const Eigen::Matrix2d expected =
      J * Eigen::Vector3d(0.49, 0.49, 0.16).asDiagonal() * J.transpose();
  EXPECT_LT((C - expected).norm(), 1e-12 * expected.norm());

  // kMedianOfMatches divides only the disparity variance by 2n/π.
  o.covariance_model = PointCovarianceModel::kMedianOfMatches;
  const Eigen::Matrix2d Cm =
      RangeBearingCovariance(rig, o, TriangulatePixel(rig, uvd), 5, Eigen::Vector3d::Zero());
  const Eigen::Matrix2d expected_m =
      J * Eigen::Vector3d(0.49, 0.49, 0.16 * std::numbers::pi / 10.0).asDiagonal() * J.transpose();
  EXPECT_LT((Cm - expected_m).norm(), 1e-12 * expected_m.norm());
}

TEST(MeasurementCovariance, RangeSigmaOfAPointStraightAheadIsTheDepthSigma) {
  StereoRig rig;  // forward-looking at the robot origin
  StereoOptions o;
  o.pixel_sigma_px = 0.0;
  o.range_sigma_floor_m = 0.0;
  const double Z = 4.0;
  const Eigen::Matrix2d C =
      RangeBearingCovariance(rig, o, Eigen::Vector3d(0, 0, Z), 3, Eigen::Vector3d::Zero());
  const double sigma_z = Z * Z * o.disparity_sigma_px / (rig.fx * rig.baseline_m);
  EXPECT_NEAR(std::sqrt(C(0, 0)), sigma_z, 1e-12);
}

TEST(MeasurementCovariance, IsSymmetricPositiveDefiniteWithFloorsAndSpread) {
  const StereoRig rig = TiltedRig();
  StereoOptions o;
  o.spread_weight = 1.0;
  o.covariance_scale = 2.0;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.5, 0.1, 1.0), Eigen::Vector3d(-2, 0.3, 6.0),
                                   Eigen::Vector3d(0, 0, 0.5)}) {
    const Eigen::Matrix2d C = RangeBearingCovariance(rig, o, p, 4, Eigen::Vector3d(0.2, 0.1, 0.05));
    EXPECT_EQ(C, C.transpose());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(C).eigenvalues().minCoeff(), 0.0);
    EXPECT_GE(C(0, 0), o.range_sigma_floor_m * o.range_sigma_floor_m);
    EXPECT_GE(C(1, 1), o.bearing_sigma_floor_rad * o.bearing_sigma_floor_rad);
  }
  // Spread only ever adds uncertainty.
  StereoOptions no_spread = o;
  no_spread.spread_weight = 0.0;
  const Eigen::Vector3d p(0.4, 0.1, 3.0);
  const Eigen::Matrix2d with = RangeBearingCovariance(rig, o, p, 4, Eigen::Vector3d(0.3, 0.1, 0.1));
  const Eigen::Matrix2d without =
      RangeBearingCovariance(rig, no_spread, p, 4, Eigen::Vector3d(0.3, 0.1, 0.1));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(with - without).eigenvalues().minCoeff(),
            -1e-15);
  EXPECT_GT(with.trace(), without.trace());
}

TEST(MeasurementCovariance, FloorsRaiseTheDiagonal) {
  StereoRig rig;
  StereoOptions o;
  o.disparity_sigma_px = 1e-6;
  o.pixel_sigma_px = 1e-6;
  o.range_sigma_floor_m = 0.05;
  o.bearing_sigma_floor_rad = 0.01;
  const Eigen::Matrix2d C =
      RangeBearingCovariance(rig, o, Eigen::Vector3d(0.1, 0, 2.0), 3, Eigen::Vector3d::Zero());
  EXPECT_NEAR(C(0, 0), 0.05 * 0.05, 1e-12);
  EXPECT_NEAR(C(1, 1), 0.01 * 0.01, 1e-12);
}

}  // namespace
}  // namespace salsa::stereo
