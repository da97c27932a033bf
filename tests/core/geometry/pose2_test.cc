#include "core/geometry/pose2.h"

#include <gtest/gtest.h>

#include "core/geometry/angles.h"
#include "core/geometry/odometry_increment.h"

namespace salsa::geometry {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);
  EXPECT_NEAR(WrapAngle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.1 - 4 * kPi), -0.1, 1e-12);
}

TEST(Pose2, ComposeWithInverseIsIdentity) {
  const Pose2 a{1.5, -2.0, 2.9};
  const Pose2 id = a.Compose(a.Inverse());
  EXPECT_NEAR(id.x_m, 0.0, 1e-12);
  EXPECT_NEAR(id.y_m, 0.0, 1e-12);
  EXPECT_NEAR(id.theta_rad, 0.0, 1e-12);
}

TEST(Pose2, TransformRoundTrips) {
  const Pose2 a{0.3, 0.7, -1.2};
  const Eigen::Vector2d p{2.0, -1.0};
  const Eigen::Vector2d back = a.InverseTransform(a.Transform(p));
  EXPECT_NEAR((back - p).norm(), 0.0, 1e-12);
}

TEST(OdometryIncrement, ApplyingTheIncrementBetweenTwoPosesReachesTheSecond) {
  const Pose2 from{1.0, 2.0, 3.0};
  const Pose2 to{-0.5, 2.5, -3.0};  // heading crosses ±pi
  const Pose2 got = ApplyIncrement(from, IncrementBetween(from, to));
  EXPECT_NEAR(got.x_m, to.x_m, 1e-12);
  EXPECT_NEAR(got.y_m, to.y_m, 1e-12);
  EXPECT_NEAR(WrapAngle(got.theta_rad - to.theta_rad), 0.0, 1e-12);
}

TEST(OdometryIncrement, PureRotationPutsTheTurnInRot1) {
  const OdometryIncrement u = IncrementBetween({0, 0, 0.2}, {0, 0, 0.5});
  EXPECT_DOUBLE_EQ(u.dtrans_m, 0.0);
  EXPECT_NEAR(u.drot1_rad, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(u.drot2_rad, 0.0);
}

}  // namespace
}  // namespace salsa::geometry
