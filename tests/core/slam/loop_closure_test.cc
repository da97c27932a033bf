// Loop closure and smoothing on the square loop (loop_world.h), with descriptor
// association: six seeds, each an 8 m square driven once plus 3 m.
#include <gtest/gtest.h>

#include "loop_world.h"

namespace salsa::slam {
namespace {

using geometry::Pose2;

double PositionError(const Pose2& a, const Pose2& b) {
  return (a.translation() - b.translation()).norm();
}

double MeanError(const PoseTrack& track, const std::vector<Pose2>& truth, size_t from, size_t to) {
  double sum = 0.0;
  for (size_t k = from; k < to; ++k) sum += PositionError(track.poses[k], truth[k]);
  return sum / static_cast<double>(to - from);
}

constexpr std::uint64_t kSeeds = 6;

TEST(LoopClosure, ReturningToTheStartReassociatesFirstLandmarksAndShrinksPoseError) {
  double before_sum = 0.0, final_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    EkfSlam slam(testing::LoopOptions(), Pose2{});
    const testing::LoopRun run = testing::RunSquareLoop(seed, slam);
    ASSERT_FALSE(run.closures.empty()) << "seed " << seed;
    const LoopClosureEvent& first = run.closures.front();
    EXPECT_LE(slam.database()[first.landmark_id].first_seen_frame, 30) << "seed " << seed;
    EXPECT_GT(first.travel_since_last_seen_m, slam.options().loop_min_travel_m);
    EXPECT_LE(first.mahalanobis_sq, slam.options().association_gate_chi2);
    EXPECT_GE(first.descriptor_matches, slam.options().min_descriptor_matches);
    EXPECT_LT(first.pose_covariance_after.trace(), first.pose_covariance_before.trace());
    EXPECT_EQ(slam.loop_closures().size(), run.closures.size());
    // No landmark of the world mapped twice (the point analogue of a doubled wall):
    // each estimate's nearest true landmark (1 m apart) is claimed at most once.
    EXPECT_GE(slam.landmark_count(), 56) << "seed " << seed;
    std::vector<int> claims(run.world.landmarks_m.size(), 0);
    for (const LandmarkEstimate& lm : slam.landmarks()) {
      size_t best = 0;
      for (size_t i = 1; i < claims.size(); ++i) {
        if ((run.world.landmarks_m[i] - lm.position_m).norm() <
            (run.world.landmarks_m[best] - lm.position_m).norm()) {
          best = i;
        }
      }
      EXPECT_LT((run.world.landmarks_m[best] - lm.position_m).norm(), 0.3);
      EXPECT_EQ(++claims[best], 1) << "seed " << seed << " landmark " << lm.id;
    }
    before_sum += run.error_before_frame[first.frame];
    final_sum += PositionError(slam.pose(), run.truth.back());
  }
  EXPECT_LT(final_sum, 0.5 * before_sum);
}

struct SmoothingErrors {
  double filtered_all = 0, smoothed_all = 0;              // mean position error, every node
  double filtered_last_side = 0, smoothed_last_side = 0;  // the 80 nodes before the loop closes
};

SmoothingErrors RunSeeds(SmootherHistory mode) {
  SmoothingErrors e;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    SlamOptions options = testing::LoopOptions();
    options.smoother_history = mode;
    EkfSlam slam(options, Pose2{});
    const testing::LoopRun run = testing::RunSquareLoop(seed, slam);
    const PoseTrack filtered = slam.FilteredTrack();
    const PoseTrack smoothed = slam.Smooth();
    EXPECT_EQ(smoothed.poses.size(), run.truth.size());
    EXPECT_EQ(filtered.poses.size(), run.truth.size());
    const size_t closing = static_cast<size_t>(run.closures.front().frame);
    e.filtered_last_side += MeanError(filtered, run.truth, closing - 80, closing) / kSeeds;
    e.smoothed_last_side += MeanError(smoothed, run.truth, closing - 80, closing) / kSeeds;
    e.filtered_all += MeanError(filtered, run.truth, 0, run.truth.size()) / kSeeds;
    e.smoothed_all += MeanError(smoothed, run.truth, 0, run.truth.size()) / kSeeds;
    for (size_t k = 0; k < smoothed.poses.size(); ++k) {
      EXPECT_LE(smoothed.covariances[k].trace(), filtered.covariances[k].trace() + 1e-12);
    }
    // Smoothing leaves the current node as the filter has it.
    EXPECT_NEAR(PositionError(smoothed.poses.back(), slam.pose()), 0.0, 1e-12);
  }
  return e;
}

TEST(LoopClosure, MapConditionedSmootherHalvesTheErrorOfPastPoses) {
  const SmoothingErrors e = RunSeeds(SmootherHistory::kMapConditioned);
  EXPECT_LT(e.smoothed_last_side, 0.5 * e.filtered_last_side);
  EXPECT_LT(e.smoothed_all, 0.6 * e.filtered_all);
}

TEST(LoopClosure, PoseMarginalSmootherHelpsLessThanMapConditioned) {
  const SmoothingErrors pm = RunSeeds(SmootherHistory::kPoseMarginal);
  const SmoothingErrors mc = RunSeeds(SmootherHistory::kMapConditioned);
  EXPECT_LT(pm.smoothed_last_side, 0.8 * pm.filtered_last_side);
  EXPECT_LT(pm.smoothed_all, pm.filtered_all);
  EXPECT_LT(mc.smoothed_all, pm.smoothed_all);
}

TEST(LoopClosure, NoHistoryMeansOnlyTheCurrentNode) {
  SlamOptions options = testing::LoopOptions();
  options.smoother_history = SmootherHistory::kNone;
  EkfSlam slam(options, Pose2{});
  slam.Predict({0.1, 1.0, 0.0});
  EXPECT_EQ(slam.Smooth().poses.size(), 1u);
  EXPECT_EQ(slam.FilteredTrack().poses.size(), 1u);
}

}  // namespace
}  // namespace salsa::slam
