// Data association through EkfSlam::Update: descriptors and gates decide together.
#include "core/slam/data_association.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/ekf_slam.h"
#include "core/slam/observation_model.h"
#include "sighting.h"
#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using AD = AssociationDecision;
using geometry::Pose2;
using testing::MakeObservation;
using testing::NoisyCopy;
using testing::RandomDescriptors;

const Eigen::Matrix2d& kR = testing::kSightingR;
using testing::See;

class Association : public ::testing::Test {
 protected:
  Association() : rng_(11), slam_(SlamOptions{}, Pose2{}) {
    desc_a_ = RandomDescriptors(12, rng_);
    desc_b_ = RandomDescriptors(12, rng_);
  }
  sim::GaussianStream rng_;
  EkfSlam slam_;
  cv::Mat desc_a_, desc_b_;
  const Eigen::Vector2d a_{3.0, 0.0}, b_{3.0, 0.1};  // 10 cm apart, inside each other's gate
};

TEST_F(Association, FirstSightingsStartLandmarks) {
  const UpdateSummary s =
      slam_.Update(std::vector{See(slam_, a_, desc_a_), See(slam_, b_, desc_b_)});
  ASSERT_EQ(s.outcomes.size(), 2u);
  EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
  EXPECT_EQ(s.outcomes[0].landmark_id, 0);
  EXPECT_EQ(s.outcomes[1].decision, AD::kNewLandmark);
  EXPECT_EQ(s.outcomes[1].landmark_id, 1);
  EXPECT_EQ(s.new_landmarks, 2);
  EXPECT_EQ(slam_.landmark_count(), 2);
}

TEST_F(Association, CloseLandmarksWithDifferentDescriptorsStayApart) {
  slam_.Update(std::vector{See(slam_, a_, desc_a_), See(slam_, b_, desc_b_)});
  ASSERT_LT(slam_.state().Innovate(0, PredictObservation(slam_.pose(), b_), kR).mahalanobis_sq,
            SlamOptions{}.association_gate_chi2);  // B is inside A's gate
  for (int frame = 0; frame < 10; ++frame) {
    // B measured 3 cm towards A: A is the nearer landmark in position, B in appearance.
    const Eigen::Vector2d b_seen = b_ + Eigen::Vector2d(0.0, -0.03);
    const UpdateSummary s =
        slam_.Update(std::vector{See(slam_, b_seen, NoisyCopy(desc_b_, 0.02, rng_)),
                                 See(slam_, a_, NoisyCopy(desc_a_, 0.02, rng_))});
    EXPECT_EQ(s.outcomes[0].decision, AD::kAssociated);
    EXPECT_EQ(s.outcomes[0].landmark_id, 1);
    EXPECT_EQ(s.outcomes[1].decision, AD::kAssociated);
    EXPECT_EQ(s.outcomes[1].landmark_id, 0);
    EXPECT_GE(s.outcomes[0].descriptor_matches, SlamOptions{}.min_descriptor_matches);
    EXPECT_GT(s.outcomes[0].nis, 0.0);
  }
  EXPECT_EQ(slam_.landmark_count(), 2);
  EXPECT_GT((slam_.state().landmark(0) - slam_.state().landmark(1)).norm(), 0.05);
}

TEST_F(Association, IdenticalDescriptorsFarOutsideTheGateDoNotAssociate) {
  slam_.Update(std::vector{See(slam_, a_, desc_a_)});
  // The same poster elsewhere (perceptual aliasing): 3 m to the side.
  const UpdateSummary s =
      slam_.Update(std::vector{See(slam_, {3.0, 3.0}, NoisyCopy(desc_a_, 0.02, rng_))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
  EXPECT_EQ(s.outcomes[0].landmark_id, 1);
  EXPECT_GT(s.outcomes[0].mahalanobis_sq, SlamOptions{}.new_landmark_gate_chi2);
  EXPECT_EQ(slam_.landmark_count(), 2);
}

// Moves sideways from `from` until d2 to landmark 0 lies between the two gates.
Eigen::Vector2d BetweenTheGates(const EkfSlam& slam, const Eigen::Vector2d& from) {
  const SlamOptions& o = slam.options();
  Eigen::Vector2d p = from;
  double d2 = 0.0;
  while (d2 < 0.5 * (o.association_gate_chi2 + o.new_landmark_gate_chi2)) {
    p.y() += 0.005;
    d2 = slam.state().Innovate(0, PredictObservation(slam.pose(), p), kR).mahalanobis_sq;
  }
  return p;
}

TEST_F(Association, TheSameObjectBetweenTheGatesDoesNeither) {
  slam_.Update(std::vector{See(slam_, a_, desc_a_)});
  const Eigen::Vector2d p = BetweenTheGates(slam_, a_);
  const double d2 =
      slam_.state().Innovate(0, PredictObservation(slam_.pose(), p), kR).mahalanobis_sq;
  ASSERT_GT(d2, slam_.options().association_gate_chi2);
  ASSERT_LT(d2, slam_.options().new_landmark_gate_chi2);
  const Eigen::VectorXd X0 = slam_.state().mean();
  const Eigen::MatrixXd P0 = slam_.state().covariance();
  const UpdateSummary s = slam_.Update(std::vector{See(slam_, p, NoisyCopy(desc_a_, 0.02, rng_))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kAmbiguous);
  EXPECT_EQ(s.outcomes[0].landmark_id, -1);
  EXPECT_EQ(slam_.landmark_count(), 1);
  EXPECT_EQ(slam_.state().mean(), X0);
  EXPECT_EQ(slam_.state().covariance(), P0);
}

TEST_F(Association, WithoutTheDistinctRuleAnythingBetweenTheGatesDoesNeither) {
  SlamOptions o;
  o.new_landmark_max_gated_matches = -1;
  EkfSlam slam(o, Pose2{});
  slam.Update(std::vector{See(slam, a_, desc_a_)});
  const Eigen::Vector2d p = BetweenTheGates(slam, a_);
  for (const cv::Mat& d : {NoisyCopy(desc_a_, 0.02, rng_), RandomDescriptors(12, rng_)}) {
    const UpdateSummary s = slam.Update(std::vector{See(slam, p, d)});
    EXPECT_EQ(s.outcomes[0].decision, AD::kAmbiguous);
    EXPECT_EQ(slam.landmark_count(), 1);
  }
  // ... and inside the association gate, unrelated descriptors are no match.
  const UpdateSummary s = slam.Update(std::vector{See(slam, a_, RandomDescriptors(12, rng_))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNoDescriptorMatch);
  EXPECT_EQ(slam.landmark_count(), 1);
}

TEST_F(Association, AnotherObjectInsideTheGateStartsALandmark) {
  // A turn there and back leaves the heading uncertain: A's gate is wide.
  slam_.Update(std::vector{See(slam_, a_, desc_a_)});
  slam_.Predict({M_PI / 2, 0.0, 0.0});
  slam_.Predict({-M_PI / 2, 0.0, 0.0});
  const Eigen::Vector2d p = a_ + Eigen::Vector2d(0.0, 0.6);  // beyond the minimum separation
  ASSERT_LT(slam_.state().Innovate(0, PredictObservation(slam_.pose(), p), kR).mahalanobis_sq,
            slam_.options().association_gate_chi2);
  const UpdateSummary s = slam_.Update(std::vector{See(slam_, p, RandomDescriptors(12, rng_))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
  EXPECT_EQ(s.outcomes[0].landmark_id, 1);
  EXPECT_LE(s.outcomes[0].descriptor_matches, slam_.options().new_landmark_max_gated_matches);
  EXPECT_EQ(slam_.landmark_count(), 2);
}

TEST(DistinctRule, WithoutTheMinimumSeparationAnotherObjectAtTheSamePointStarts) {
  sim::GaussianStream rng(3);
  SlamOptions o;
  o.min_new_landmark_separation_m = -1.0;
  EkfSlam slam(o, Pose2{});
  const Eigen::Vector2d a(3.0, 0.0);
  slam.Update(std::vector{See(slam, a, RandomDescriptors(12, rng))});
  const UpdateSummary s = slam.Update(std::vector{See(slam, a, RandomDescriptors(12, rng))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
  EXPECT_EQ(slam.landmark_count(), 2);
}

TEST(MinimumSeparation, NoLandmarkStartsBesideAMappedOneSeenFromTheSameSide) {
  sim::GaussianStream rng(5);
  SlamOptions o;
  o.min_new_landmark_separation_m = 0.25;
  EkfSlam slam(o, Pose2{});
  const Eigen::Vector2d a(3.0, 0.0);
  slam.Update(std::vector{See(slam, a, RandomDescriptors(12, rng))});
  const Eigen::VectorXd X0 = slam.state().mean();
  const Eigen::MatrixXd P0 = slam.state().covariance();
  // Unlike A (the distinct rule would start it), 12 cm from A: refused.
  UpdateSummary s =
      slam.Update(std::vector{See(slam, a + Eigen::Vector2d(0, 0.12), RandomDescriptors(12, rng))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kTooClose);
  EXPECT_EQ(s.outcomes[0].landmark_id, -1);
  EXPECT_EQ(slam.landmark_count(), 1);
  EXPECT_EQ(slam.state().mean(), X0);
  EXPECT_EQ(slam.state().covariance(), P0);
  // 40 cm from A: another object.
  s = slam.Update(std::vector{See(slam, a + Eigen::Vector2d(0, 0.40), RandomDescriptors(12, rng))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
  EXPECT_EQ(slam.landmark_count(), 2);

  // From the other side of A's wall, 12 cm from it: a poster on its back.
  slam.Predict({0.0, 6.0, M_PI});  // to (6, 0), facing -x
  s = slam.Update(
      std::vector{See(slam, a + Eigen::Vector2d(0, -0.12), RandomDescriptors(12, rng))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
  EXPECT_EQ(slam.landmark_count(), 3);

  // Off, the 12 cm one starts a landmark.
  SlamOptions off;
  off.min_new_landmark_separation_m = -1.0;
  EkfSlam plain(off, Pose2{});
  plain.Update(std::vector{See(plain, a, RandomDescriptors(12, rng))});
  s = plain.Update(
      std::vector{See(plain, a + Eigen::Vector2d(0, 0.12), RandomDescriptors(12, rng))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNewLandmark);
}

TEST(MinimumSeparation, CountsTheMeanLineOfSightOfEverySighting) {
  sim::GaussianStream rng(8);
  SlamOptions o;  // the defaults: 0.4 m, 60 deg
  EkfSlam slam(o, Pose2{});
  const Eigen::Vector2d a(3.0, 0.0);
  const cv::Mat desc_a = RandomDescriptors(12, rng);
  slam.Update(std::vector{See(slam, a, desc_a)});                 // first line of sight: 0 deg
  slam.Predict({M_PI / 4, 3.0 * std::sqrt(2.0), -3 * M_PI / 4});  // to (3, 3), facing -y
  for (int k = 0; k < 3; ++k) {  // three sightings along -90 deg: the mean is -72 deg
    const UpdateSummary s = slam.Update(std::vector{See(slam, a, NoisyCopy(desc_a, 0.02, rng))});
    ASSERT_EQ(s.outcomes[0].decision, AD::kAssociated);
  }
  // Another region 12 cm from A, seen along -88 deg: 16 deg from A's mean line of
  // sight (88 deg from its first).
  const UpdateSummary s = slam.Update(std::vector{See(
      slam, slam.state().landmark(0) + Eigen::Vector2d(0.12, 0.0), RandomDescriptors(12, rng))});
  EXPECT_EQ(s.outcomes[0].decision, AD::kTooClose);
  EXPECT_EQ(slam.landmark_count(), 1);
}

TEST_F(Association, AFewMatchesInsideTheGateAreNoDescriptorMatch) {
  SlamOptions o;  // without tracking, which takes a few matches of a landmark just
  o.track_min_descriptor_matches = -1;  // seen (tracking_association_test.cc)
  EkfSlam slam(o, Pose2{});
  slam.Update(std::vector{See(slam, a_, desc_a_)});
  // Half of A's keypoints (a partial view): more than the distinct rule allows,
  // fewer than an association needs.
  cv::Mat d;
  // One draw per statement (argument order is unspecified; gcc's, right to left).
  const cv::Mat others = RandomDescriptors(7, rng_);
  const cv::Mat noisy = NoisyCopy(desc_a_.rowRange(0, 5), 0.02, rng_);
  cv::vconcat(noisy, others, d);
  const UpdateSummary s = slam.Update(std::vector{See(slam, a_, d)});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNoDescriptorMatch);
  EXPECT_GT(s.outcomes[0].descriptor_matches, slam.options().new_landmark_max_gated_matches);
  EXPECT_LT(s.outcomes[0].descriptor_matches, slam.options().min_descriptor_matches);
  EXPECT_EQ(slam.landmark_count(), 1);
}

TEST_F(Association, OneObservationPerLandmarkPerFrame) {
  slam_.Update(std::vector{See(slam_, a_, desc_a_)});
  const UpdateSummary s =
      slam_.Update(std::vector{See(slam_, a_ + Eigen::Vector2d(0, 0.02),
                                   desc_a_.rowRange(0, SlamOptions{}.min_descriptor_matches)
                                       .clone()),  // a candidate, fewer matches
                               See(slam_, a_, NoisyCopy(desc_a_, 0.02, rng_))});
  EXPECT_EQ(s.outcomes[1].decision, AD::kAssociated);  // more descriptor matches wins
  EXPECT_EQ(s.outcomes[0].decision, AD::kLostConflict);
  EXPECT_EQ(s.associated, 1);
  EXPECT_EQ(slam_.database()[0].times_observed, 2);
}

TEST_F(Association, NewLandmarkNeedsRangeBoundsAndDescriptors) {
  const SlamOptions o;
  const UpdateSummary s = slam_.Update(std::vector{
      MakeObservation(o.max_new_landmark_range_m + 1.0, 0.0, kR, desc_a_),
      MakeObservation(o.min_new_landmark_range_m / 2, 0.0, kR, desc_a_),
      MakeObservation(2.0, 1.0, kR,
                      desc_a_.rowRange(0, o.min_new_landmark_descriptors - 1).clone()),
      MakeObservation(std::nan(""), 0.0, kR, desc_a_), MakeObservation(2.0, 0.0, -kR, desc_a_)});
  EXPECT_EQ(s.outcomes[0].decision, AD::kRangeOutOfBounds);
  EXPECT_EQ(s.outcomes[1].decision, AD::kRangeOutOfBounds);
  EXPECT_EQ(s.outcomes[2].decision, AD::kTooFewDescriptors);
  EXPECT_EQ(s.outcomes[3].decision, AD::kInvalidMeasurement);
  EXPECT_EQ(s.outcomes[4].decision, AD::kInvalidMeasurement);
  EXPECT_EQ(slam_.landmark_count(), 0);
}

TEST_F(Association, OracleKeysAssociateWhateverTheGatesSay) {
  const std::vector<std::string> keys{"feature_a", "", "feature_a"};
  const UpdateSummary s0 = slam_.UpdateWithKnownAssociation(
      std::vector{See(slam_, a_, desc_a_), See(slam_, b_, desc_b_), See(slam_, a_, desc_a_)}, keys);
  EXPECT_EQ(s0.outcomes[0].decision, AD::kNewLandmark);
  EXPECT_EQ(s0.outcomes[1].decision, AD::kNoOracleKey);
  EXPECT_EQ(s0.outcomes[2].decision, AD::kLostConflict);
  // Far from the landmark and with unrelated descriptors, the key still decides.
  const std::vector<std::string> key1{"feature_a"};
  const UpdateSummary s1 = slam_.UpdateWithKnownAssociation(
      std::vector{See(slam_, {3.0, 1.0}, RandomDescriptors(5, rng_))}, key1);
  EXPECT_EQ(s1.outcomes[0].decision, AD::kAssociated);
  EXPECT_EQ(s1.outcomes[0].landmark_id, 0);
  EXPECT_GT(s1.outcomes[0].mahalanobis_sq, SlamOptions{}.new_landmark_gate_chi2);
  EXPECT_EQ(s1.outcomes[0].descriptor_matches, 0);
  EXPECT_EQ(slam_.landmark_count(), 1);
}

// An object of 30 keypoints across the robot's view at (3, y), y in [-0.58, 0.58].
struct Keypoints {
  std::vector<Eigen::Vector2d> world;
  cv::Mat descriptors;
};

Keypoints ObjectAcrossTheView(sim::GaussianStream& rng) {
  Keypoints k;
  for (int r = 0; r < 30; ++r) k.world.emplace_back(3.0, -0.58 + 0.04 * r);
  k.descriptors = RandomDescriptors(30, rng);
  return k;
}

// The view from the filter's pose of rows [first, last) with its point at their
// mean, bearing σ 1.5 deg.
stereo::Observation ViewOfRows(const EkfSlam& slam, const Keypoints& k, int first, int last,
                               sim::GaussianStream& rng) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int r = first; r < last; ++r) mean += k.world[r] / (last - first);
  const Eigen::Vector2d z = PredictObservation(slam.pose(), mean);
  const Eigen::Matrix2d R =
      Eigen::Vector2d(0.05 * 0.05, std::pow(geometry::DegToRad(1.5), 2)).asDiagonal();
  stereo::Observation o =
      MakeObservation(z.x(), z.y(), R, NoisyCopy(k.descriptors.rowRange(first, last), 0.02, rng));
  for (int r = first; r < last; ++r)
    o.row_points_robot_m.push_back(k.world[r]);  // pose is the origin
  return o;
}

TEST_F(Association, APartOfTheObjectIsOffItsAnchor) {
  const Keypoints k = ObjectAcrossTheView(rng_);
  SlamOptions gate;  // the anchor gate alone, without the anchored measurement
  gate.anchored_measurement = false;
  EkfSlam slam(gate, Pose2{});
  slam.Update(std::vector{ViewOfRows(slam, k, 0, 30, rng_)});
  ASSERT_EQ(slam.database()[0].row_offsets_m.size(), 30u);

  // The left half alone (its point 0.30 m, 5.7 deg, off the object's centre:
  // inside the association gate, outside the anchor gate), then the whole.
  UpdateSummary s = slam.Update(std::vector{ViewOfRows(slam, k, 15, 30, rng_)});
  EXPECT_LE(s.outcomes[0].mahalanobis_sq, SlamOptions{}.association_gate_chi2);
  EXPECT_EQ(s.outcomes[0].decision, AD::kOffAnchor);
  EXPECT_GE(s.outcomes[0].descriptor_matches, 10);
  s = slam.Update(std::vector{ViewOfRows(slam, k, 0, 30, rng_)});
  EXPECT_EQ(s.outcomes[0].decision, AD::kAssociated);

  SlamOptions off = gate;
  off.anchor_gate_chi2 = -1.0;
  EkfSlam plain(off, Pose2{});
  plain.Update(std::vector{ViewOfRows(plain, k, 0, 30, rng_)});
  s = plain.Update(std::vector{ViewOfRows(plain, k, 15, 30, rng_)});
  EXPECT_EQ(s.outcomes[0].decision, AD::kAssociated);
}

TEST_F(Association, AnAnchoredMeasurementOfAPartMeasuresTheWholeObject) {
  const Keypoints k = ObjectAcrossTheView(rng_);
  EkfSlam slam(SlamOptions{}, Pose2{});  // anchored measurements on by default
  slam.Update(std::vector{ViewOfRows(slam, k, 0, 30, rng_)});
  const Eigen::Vector2d first = slam.state().landmark(0);

  // The left half, 0.30 m off the centre: associated, and measured at the centre.
  for (int i = 0; i < 5; ++i) {
    const stereo::Observation half = ViewOfRows(slam, k, 15, 30, rng_);
    const UpdateSummary s = slam.Update(std::vector{half});
    ASSERT_EQ(s.outcomes[0].decision, AD::kAssociated);
    ASSERT_TRUE(s.outcomes[0].anchored_z.has_value());
    const Eigen::Vector2d z = *s.outcomes[0].anchored_z;
    EXPECT_NEAR(z.x(), first.norm(), 1e-6);
    EXPECT_NEAR(z.y(), std::atan2(first.y(), first.x()), 1e-6);
    // Exact keypoints imply one point (no spread): the scaled covariance alone.
    const Eigen::Matrix2d scaled = slam.options().anchored_covariance_scale * half.covariance;
    EXPECT_LT((s.outcomes[0].anchored_covariance - scaled).norm(), 1e-9 * scaled.norm());
  }
  EXPECT_LT((slam.state().landmark(0) - first).norm(), 1e-3);

  // Without anchors or the anchored measurement the landmark walks to the half.
  SlamOptions off;
  off.anchored_measurement = false;
  off.anchor_gate_chi2 = -1.0;
  EkfSlam plain(off, Pose2{});
  plain.Update(std::vector{ViewOfRows(plain, k, 0, 30, rng_)});
  for (int i = 0; i < 5; ++i) plain.Update(std::vector{ViewOfRows(plain, k, 15, 30, rng_)});
  EXPECT_GT((plain.state().landmark(0) - first).norm(), 0.1);
}

TEST_F(Association, RowsFirstStoredFromAnAnchoredViewKeepTheLandmarksPoint) {
  const Keypoints k = ObjectAcrossTheView(rng_);
  EkfSlam slam(SlamOptions{}, Pose2{});  // anchored measurements on by default
  slam.Update(std::vector{ViewOfRows(slam, k, 0, 20, rng_)});  // rows 0-19: point at y -0.20
  const Eigen::Vector2d first = slam.state().landmark(0);
  // Rows 10-29: rows 20-29 are new, stored with offsets from the anchored point.
  UpdateSummary s = slam.Update(std::vector{ViewOfRows(slam, k, 10, 30, rng_)});
  ASSERT_EQ(s.outcomes[0].decision, AD::kAssociated);
  ASSERT_EQ(slam.database()[0].row_offsets_m.size(), 30u);
  // Their offsets are from the landmark's point (heading 0), not from this view's
  // point at y +0.20 (0.40 m away).
  for (int r = 20; r < 30; ++r) {
    const Eigen::Vector2d expected = k.world[r] - first;
    EXPECT_LT((slam.database()[0].row_offsets_m[r] - expected).norm(), 1e-6) << "row " << r;
  }
}

TEST(DecisionName, NamesEveryDecision) {
  EXPECT_EQ(DecisionName(AD::kAssociated), "associated");
  EXPECT_EQ(DecisionName(AD::kAmbiguous), "ambiguous");
  EXPECT_EQ(DecisionName(AD::kNoOracleKey), "no_oracle_key");
  EXPECT_EQ(DecisionName(AD::kOffAnchor), "off_anchor");
  EXPECT_EQ(DecisionName(AD::kTooClose), "too_close");
}

}  // namespace
}  // namespace salsa::slam
