// EkfSlam: EKF-SLAM with descriptor-based data association (PAPER_NOTES §5). Owns
// the filter state, the landmark database, the loop-closure log and the history for
// the RTS smoother. Per tick: Predict(odometry), then Update(observations).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/geometry/odometry_increment.h"
#include "core/geometry/pose2.h"
#include "core/slam/data_association.h"
#include "core/slam/ekf_state.h"
#include "core/slam/landmark_database.h"
#include "core/slam/rts_smoother.h"
#include "core/slam/slam_options.h"
#include "core/slam/update_summary.h"
#include "core/stereo/observation.h"

namespace salsa::slam {

struct LandmarkEstimate {
  int id = -1;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // world frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // m^2
  int descriptor_count = 0;
  int times_observed = 0;
  int first_seen_frame = -1;
  int last_seen_frame = -1;
};

class EkfSlam {
 public:
  // options must be valid (checked with an assert: validate at the edge that read them).
  EkfSlam(const SlamOptions& options, const geometry::Pose2& initial_pose,
          const Eigen::Matrix3d& initial_pose_cov = Eigen::Matrix3d::Zero());

  // Motion update with one odometry increment. O(n) for the filter; with
  // SmootherHistory::kMapConditioned also an O(n^3) solve for the smoother history
  // when the previous Update changed the state (O(n) after predictions alone).
  void Predict(const geometry::OdometryIncrement& u);

  // Associates (data_association.h), then updates sequentially with every associated
  // observation in observation order (O(n^2) each), then starts the new landmarks
  // from the updated pose. Each call is one frame.
  UpdateSummary Update(std::span<const stereo::Observation> observations);

  // Oracle mode for ablations: the caller names the true object behind each
  // observation (same order; "" = none, which is skipped as kNoOracleKey). A key
  // seen before updates its landmark whatever the gates say; a new key starts a
  // landmark when the range bounds allow. Descriptors are still matched (reported)
  // and merged. A key used twice in one frame: the second is kLostConflict.
  UpdateSummary UpdateWithKnownAssociation(std::span<const stereo::Observation> observations,
                                           std::span<const std::string> oracle_object_keys);

  // RTS-smoothed poses, node 0 (initial) to node predict_count() (current); see
  // rts_smoother.h. With SmootherHistory::kNone only the current node.
  PoseTrack Smooth() const;
  // Filtered poses and pose covariances with the same indexing as Smooth() (node k:
  // after Predict k and the updates that followed it); with kNone only the current node.
  PoseTrack FilteredTrack() const;

  geometry::Pose2 pose() const { return state_.pose(); }
  Eigen::Matrix3d pose_covariance() const { return state_.pose_covariance(); }
  double PoseNees(const geometry::Pose2& truth) const;

  int landmark_count() const { return state_.landmark_count(); }
  std::vector<LandmarkEstimate> landmarks() const;
  const EkfState& state() const { return state_; }  // full X and P, e.g. for ellipses
  const LandmarkDatabase& database() const { return database_; }

  double distance_travelled_m() const { return travel_m_; }
  int frame_count() const { return frame_; }
  int predict_count() const { return predicts_; }
  const std::vector<LoopClosureEvent>& loop_closures() const { return loop_closures_; }
  const SlamOptions& options() const { return options_; }

 private:
  UpdateSummary Apply(std::span<const stereo::Observation> observations,
                      std::vector<AssociationProposal>& proposals);

  SlamOptions options_;
  EkfState state_;
  LandmarkDatabase database_;
  std::vector<PoseHistoryNode> history_;
  std::vector<LoopClosureEvent> loop_closures_;
  std::unordered_map<std::string, int> oracle_landmarks_;
  bool map_changed_ = true;  // an update or new landmark since the last Predict
  double travel_m_ = 0.0;
  int frame_ = 0;
  int predicts_ = 0;
};

}  // namespace salsa::slam
