// Tracking (SlamOptions::track_min_descriptor_matches): a landmark seen a moment
// ago takes an observation with fewer descriptor matches than a loop closure
// needs, when it is the only landmark near the observation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/data_association.h"
#include "core/slam/ekf_slam.h"
#include "sighting.h"
#include "synthetic_world.h"

namespace salsa::slam {
namespace {

using AD = AssociationDecision;
using geometry::Pose2;
using testing::NoisyCopy;
using testing::RandomDescriptors;
using testing::See;

SlamOptions Tracking(int matches) {
  SlamOptions o;
  o.track_min_descriptor_matches = matches;
  return o;
}

class TrackingAssociation : public ::testing::Test {
 protected:
  TrackingAssociation() : rng_(23) { desc_a_ = RandomDescriptors(12, rng_); }

  // A second view of A that shares 5 of its 12 rows (the object's scale changed):
  // fewer than min_descriptor_matches, more than the distinct rule's 1.
  cv::Mat FewRowsOfA() {
    const cv::Mat others = RandomDescriptors(7, rng_);
    const cv::Mat noisy = NoisyCopy(desc_a_.rowRange(0, 5), 0.02, rng_);
    cv::Mat d;
    cv::vconcat(noisy, others, d);
    return d;
  }

  sim::GaussianStream rng_;
  cv::Mat desc_a_;
  const Eigen::Vector2d a_{3.0, 0.0};
};

TEST(TrackingOptions, OnByDefault) {
  EXPECT_EQ(SlamOptions{}.track_min_descriptor_matches, 3);
  EXPECT_TRUE(SlamOptions{}.anchored_spread_covariance);
}

TEST_F(TrackingAssociation, ALandmarkJustSeenTakesAFewMatches) {
  EkfSlam slam(Tracking(3), Pose2{});
  slam.Update(std::vector{See(slam, a_, desc_a_)});
  slam.Predict({0.0, 0.3, 0.0});
  const UpdateSummary s = slam.Update(std::vector{See(slam, a_, FewRowsOfA())});
  EXPECT_EQ(s.outcomes[0].decision, AD::kAssociated);
  EXPECT_EQ(s.outcomes[0].landmark_id, 0);
  EXPECT_LT(s.outcomes[0].descriptor_matches, slam.options().min_descriptor_matches);
  EXPECT_GE(s.outcomes[0].descriptor_matches, 3);
  EXPECT_EQ(slam.database()[0].times_observed, 2);
  // The unmatched rows of the new view joined the landmark's set.
  EXPECT_GT(slam.database()[0].descriptors.rows, desc_a_.rows);
}

TEST_F(TrackingAssociation, OffTheSameViewIsNoDescriptorMatch) {
  EkfSlam slam(Tracking(-1), Pose2{});
  slam.Update(std::vector{See(slam, a_, desc_a_)});
  slam.Predict({0.0, 0.3, 0.0});
  const UpdateSummary s = slam.Update(std::vector{See(slam, a_, FewRowsOfA())});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNoDescriptorMatch);
  EXPECT_EQ(slam.database()[0].times_observed, 1);
}

TEST_F(TrackingAssociation, EndsAfterTrackMaxTravel) {
  SlamOptions o = Tracking(3);
  o.track_max_travel_m = 1.0;
  EkfSlam slam(o, Pose2{});
  slam.Update(std::vector{See(slam, a_, desc_a_)});
  for (int k = 0; k < 6; ++k) slam.Predict({0.0, 0.25, 0.0});  // 1.5 m towards A
  const UpdateSummary s = slam.Update(std::vector{See(slam, a_, FewRowsOfA())});
  EXPECT_LE(s.outcomes[0].mahalanobis_sq, o.association_gate_chi2);
  EXPECT_EQ(s.outcomes[0].decision, AD::kNoDescriptorMatch);
  // A full view still associates, and restarts the track.
  const UpdateSummary full =
      slam.Update(std::vector{See(slam, a_, NoisyCopy(desc_a_, 0.02, rng_))});
  ASSERT_EQ(full.outcomes[0].decision, AD::kAssociated);
  const UpdateSummary again = slam.Update(std::vector{See(slam, a_, FewRowsOfA())});
  EXPECT_EQ(again.outcomes[0].decision, AD::kAssociated);
}

TEST_F(TrackingAssociation, NeedsTheOnlyLandmarkNearTheObservation) {
  EkfSlam slam(Tracking(3), Pose2{});
  const Eigen::Vector2d b(3.0, 0.1);  // 10 cm beside A, inside its gate
  slam.Update(std::vector{See(slam, a_, desc_a_), See(slam, b, RandomDescriptors(12, rng_))});
  ASSERT_EQ(slam.landmark_count(), 2);
  const UpdateSummary s = slam.Update(std::vector{See(slam, a_, FewRowsOfA())});
  EXPECT_EQ(s.outcomes[0].decision, AD::kNoDescriptorMatch);
  EXPECT_EQ(slam.database()[0].times_observed, 1);
}

TEST_F(TrackingAssociation, StillNeedsTrackMinMatches) {
  EkfSlam slam(Tracking(6), Pose2{});
  slam.Update(std::vector{See(slam, a_, desc_a_)});
  const UpdateSummary s = slam.Update(std::vector{See(slam, a_, FewRowsOfA())});  // 5 matches
  EXPECT_EQ(s.outcomes[0].decision, AD::kNoDescriptorMatch);
}

TEST(TrackingOptions, AreValidated) {
  SlamOptions o;
  o.track_min_descriptor_matches = o.min_descriptor_matches + 1;
  ASSERT_TRUE(o.Validate().has_value());
  EXPECT_EQ(o.Validate()->rfind("track_min_descriptor_matches ", 0), 0u) << *o.Validate();
  o = SlamOptions{};
  o.track_min_descriptor_matches = -2;
  EXPECT_TRUE(o.Validate().has_value());
  o = SlamOptions{};
  o.track_max_travel_m = 0.0;
  ASSERT_TRUE(o.Validate().has_value());
  EXPECT_EQ(o.Validate()->rfind("track_max_travel_m ", 0), 0u) << *o.Validate();
  o.track_max_travel_m = o.loop_min_travel_m + 1.0;
  EXPECT_TRUE(o.Validate().has_value());
  o.track_max_travel_m = o.loop_min_travel_m;
  EXPECT_EQ(o.Validate(), std::nullopt);
}

}  // namespace
}  // namespace salsa::slam
