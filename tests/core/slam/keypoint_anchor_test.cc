#include "core/slam/keypoint_anchor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angles.h"
#include "core/geometry/pose2.h"
#include "core/slam/observation_model.h"
#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using geometry::DegToRad;
using geometry::Pose2;

// An object of 12 keypoints along a wall segment, centred on `centre`.
std::vector<Eigen::Vector2d> ObjectKeypoints(const Eigen::Vector2d& centre) {
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < 12; ++k)
    out.push_back(centre + Eigen::Vector2d(-0.33 + 0.06 * k, 0.02 * (k % 3)));
  return out;
}

// The robot-frame view from `pose` of the keypoints `rows` (world points), with
// the observation's point at world point `point`.
stereo::Observation View(const Pose2& pose, const std::vector<Eigen::Vector2d>& rows,
                         const Eigen::Vector2d& point) {
  const Eigen::Vector2d z = PredictObservation(pose, point);
  const Eigen::Matrix2d R = Eigen::Vector2d(0.03 * 0.03, std::pow(DegToRad(1.0), 2)).asDiagonal();
  sim::GaussianStream rng(1);
  stereo::Observation o =
      testing::MakeObservation(z.x(), z.y(), R, testing::RandomDescriptors(rows.size(), rng));
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  for (const Eigen::Vector2d& w : rows) {
    const Eigen::Vector2d d = w - pose.translation();
    o.row_points_robot_m.emplace_back(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
  return o;
}

TEST(KeypointAnchor, OffsetsAreWorldFrameAndViewIndependent) {
  const Eigen::Vector2d centre(4.0, 1.0);
  const std::vector<Eigen::Vector2d> kps = ObjectKeypoints(centre);
  const auto a = RowOffsets(View({0.0, 0.0, 0.2}, kps, centre), 0.2);
  const auto b = RowOffsets(View({2.0, -1.0, 1.1}, kps, centre), 1.1);
  ASSERT_EQ(a.size(), kps.size());
  for (size_t k = 0; k < kps.size(); ++k) {
    EXPECT_NEAR((a[k] - (kps[k] - centre)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((b[k] - a[k]).norm(), 0.0, 1e-9);
  }
  EXPECT_TRUE(
      RowOffsets(testing::MakeObservation(1.0, 0.0, Eigen::Matrix2d::Identity(), cv::Mat()), 0.0)
          .empty());
}

// First sighting: the whole object. Later, from elsewhere and turned, a region
// covering the right third (its point 0.22 m off the centre) whose keypoints
// match the stored ones: the anchored point is the whole object's, and the
// disagreement is far outside chi2(2) at 0.99 (9.21); the whole object agrees.
TEST(KeypointAnchor, PartOfTheObjectDisagreesWithItsAnchor) {
  const Eigen::Vector2d centre(4.0, 1.0);
  const std::vector<Eigen::Vector2d> kps = ObjectKeypoints(centre);
  const auto offsets = RowOffsets(View({0.0, 0.0, 0.0}, kps, centre), 0.0);

  const Pose2 later{2.6, 0.2, DegToRad(25.0)};
  const std::vector<Eigen::Vector2d> part(kps.begin() + 8, kps.end());
  Eigen::Vector2d part_centre = Eigen::Vector2d::Zero();
  for (const auto& p : part) part_centre += p / part.size();
  const stereo::Observation o = View(later, part, part_centre);
  std::vector<int> pairs = {8, 9, 10, 11};
  const auto anchored = AnchoredPoint(o, pairs, offsets, later.theta_rad, 3);
  ASSERT_TRUE(anchored);
  const Eigen::Vector2d truth = View(later, {centre}, centre).row_points_robot_m[0];
  EXPECT_NEAR((*anchored - truth).norm(), 0.0, 1e-9);
  EXPECT_GT(AnchorDisagreementChi2(o, *anchored), 30.0);  // measured 64.7

  const stereo::Observation whole = View(later, kps, centre);
  std::vector<int> all(12);
  for (int k = 0; k < 12; ++k) all[k] = k;
  EXPECT_NEAR(
      AnchorDisagreementChi2(whole, *AnchoredPoint(whole, all, offsets, later.theta_rad, 3)), 0.0,
      1e-12);

  // Too few pairs, or no geometry on either side: no anchor.
  EXPECT_FALSE(AnchoredPoint(o, {8, -1, -1, -1}, offsets, later.theta_rad, 3));
  EXPECT_FALSE(AnchoredPoint(o, pairs, {}, later.theta_rad, 3));
}

TEST(KeypointAnchor, MedianIgnoresAWrongPair) {
  const Eigen::Vector2d centre(3.0, 0.0);
  const std::vector<Eigen::Vector2d> kps = ObjectKeypoints(centre);
  const auto offsets = RowOffsets(View({}, kps, centre), 0.0);
  const stereo::Observation o = View({}, kps, centre);
  std::vector<int> pairs(12);
  for (int k = 0; k < 12; ++k) pairs[k] = k;
  pairs[0] = 11;  // a descriptor mismatch pairs the leftmost keypoint with the rightmost row
  EXPECT_NEAR((*AnchoredPoint(o, pairs, offsets, 0.0, 3) - Eigen::Vector2d(3.0, 0.0)).norm(), 0.0,
              0.02);
}

// Each pair implies the point plus its keypoint's own range error: the spread
// is their sample covariance, and the anchored covariance adds the median's
// share of it, in (range, bearing), to the scaled region covariance.
TEST(KeypointAnchor, CovarianceGrowsWithTheSpreadOfFewPairs) {
  const Eigen::Vector2d centre(6.0, 0.0);
  const std::vector<Eigen::Vector2d> kps = ObjectKeypoints(centre);
  const auto offsets = RowOffsets(View({}, kps, centre), 0.0);
  stereo::Observation o = View({}, kps, centre);
  const double errs[4] = {0.3, -0.3, 0.3, -0.3};  // along the line of sight (x)
  std::vector<int> pairs(12, -1);
  for (int k = 0; k < 4; ++k) {
    o.row_points_robot_m[k].x() += errs[k];
    pairs[k] = k;
  }
  const std::optional<Anchor> a = AnchorOf(o, pairs, offsets, 0.0, 3);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->pairs, 4);
  EXPECT_NEAR(a->spread_m2(0, 0), 4 * 0.09 / 3, 1e-9);  // sample variance, n - 1
  EXPECT_NEAR(a->spread_m2(1, 1), 0.0, 1e-12);
  EXPECT_NEAR((a->point_robot_m - centre).norm(), 0.0, 1e-9);

  const Eigen::Matrix2d R = o.covariance;
  EXPECT_EQ(AnchoredCovariance(*a, R, 0.25, false), Eigen::Matrix2d(0.25 * R));
  const Eigen::Matrix2d C = AnchoredCovariance(*a, R, 0.25, true);
  // Range along x at bearing 0: var(range) gains (pi/2) * 0.12 / 4, bearing nothing.
  EXPECT_NEAR(C(0, 0), 0.25 * R(0, 0) + geometry::kPi / 2 * 0.12 / 4, 1e-9);
  EXPECT_NEAR(C(1, 1), 0.25 * R(1, 1), 1e-12);
  EXPECT_NEAR(C(0, 1), C(1, 0), 1e-15);

  // Fewer than 3 pairs: nothing to estimate a spread from, the region's own covariance.
  const std::vector<int> two = {0, 1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  const std::optional<Anchor> b = AnchorOf(o, two, offsets, 0.0, 1);
  ASSERT_TRUE(b);
  EXPECT_EQ(AnchoredCovariance(*b, R, 0.25, true), R);
}

}  // namespace
}  // namespace salsa::slam
