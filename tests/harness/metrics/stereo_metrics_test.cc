#include "harness/metrics/stereo_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angles.h"

namespace salsa::harness {
namespace {

using geometry::kPi;

StereoSample Sample(double range_error_m, double bearing_error_rad) {
  // Robot at (1, 1) facing +y; the object 2 m ahead and 2 m to its left.
  StereoSample s;
  s.robot_truth = {1.0, 1.0, kPi / 2};
  s.object_world_m = {-1.0, 3.0};
  s.range_m = std::sqrt(8.0) + range_error_m;
  s.bearing_rad = kPi / 4 + bearing_error_rad;
  s.covariance = Eigen::Vector2d(0.1 * 0.1, 0.01 * 0.01).asDiagonal();
  return s;
}

TEST(StereoMetrics, ExactObservationsHaveNoError) {
  const StereoMetrics m = ComputeStereoMetrics({Sample(0, 0), Sample(0, 0)});
  EXPECT_EQ(m.observations, 2);
  EXPECT_NEAR(m.stereo_range_rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(m.stereo_bearing_rmse_deg, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.stereo_range_within_2sigma_frac, 1.0);
  EXPECT_DOUBLE_EQ(m.stereo_bearing_within_2sigma_frac, 1.0);
}

TEST(StereoMetrics, MeanIsSignedRmseIsNotAndTwoSigmaUsesEachCovariance) {
  const StereoMetrics m = ComputeStereoMetrics({Sample(0.1, 0.01), Sample(-0.3, -0.03)});
  EXPECT_NEAR(m.stereo_range_mean_error_m, -0.1, 1e-12);
  EXPECT_NEAR(m.stereo_range_rmse_m, std::sqrt((0.01 + 0.09) / 2), 1e-12);
  EXPECT_NEAR(m.stereo_bearing_mean_error_deg, geometry::RadToDeg(-0.01), 1e-9);
  EXPECT_NEAR(m.stereo_bearing_rmse_deg, geometry::RadToDeg(std::sqrt((1e-4 + 9e-4) / 2)), 1e-9);
  EXPECT_DOUBLE_EQ(m.stereo_range_within_2sigma_frac, 0.5);    // 0.1 <= 0.2 < 0.3
  EXPECT_DOUBLE_EQ(m.stereo_bearing_within_2sigma_frac, 0.5);  // 0.01 <= 0.02 < 0.03
}

TEST(StereoMetrics, BearingErrorWrapsAcrossPi) {
  StereoSample s;
  s.robot_truth = {0.0, 0.0, 0.0};
  s.object_world_m = {-2.0, -1e-3};  // true bearing just above -pi
  s.range_m = std::hypot(2.0, 1e-3);
  s.bearing_rad = kPi;  // measured on the other side of the cut
  const StereoMetrics m = ComputeStereoMetrics({s});
  EXPECT_LT(m.stereo_bearing_rmse_deg, 0.1);
}

TEST(StereoMetrics, NoObservationsIsNaN) {
  const StereoMetrics m = ComputeStereoMetrics({});
  EXPECT_EQ(m.observations, 0);
  EXPECT_TRUE(std::isnan(m.stereo_range_rmse_m));
  EXPECT_TRUE(std::isnan(m.stereo_bearing_within_2sigma_frac));
}

}  // namespace
}  // namespace salsa::harness
