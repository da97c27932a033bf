// UpdateSummary: what EkfSlam::Update did with each observation of one frame.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.h"

namespace salsa::slam {

enum class AssociationDecision {
  kAssociated,   // updated the filter with landmark `landmark_id`
  kNewLandmark,  // started landmark `landmark_id`
  kAmbiguous,  // no landmark in the association gate, but one inside the new-landmark gate: neither
  kNoDescriptorMatch,   // landmarks in the association gate, none with enough descriptor matches:
                        // neither
  kLostConflict,        // its only candidates were taken by better-scoring observations this frame
  kOffAnchor,           // descriptors match a landmark, but its point is not where the matched
                        // keypoints put that landmark (a part of the object): neither
  kRangeOutOfBounds,    // would start a landmark, but range is outside [min,
                        // max]_new_landmark_range_m
  kTooFewDescriptors,   // would start a landmark, but has fewer than min_new_landmark_descriptors
                        // rows
  kTooClose,            // would start a landmark, but its point lies within
                        // min_new_landmark_separation_m of a landmark seen from the
                        // same side (separation_max_sight_angle_deg)
  kInvalidMeasurement,  // non-finite or non-positive range, or covariance not positive definite
  kNoOracleKey,         // oracle mode: the caller gave no key for it
};

std::string_view DecisionName(AssociationDecision d);

struct ObservationOutcome {
  AssociationDecision decision = AssociationDecision::kInvalidMeasurement;
  int landmark_id = -1;  // associated or new landmark; -1 otherwise
  double mahalanobis_sq =
      -1.0;  // against the chosen landmark, else the smallest over all
             // landmarks, at gating time (before this frame's updates); -1: no landmarks
  int descriptor_matches = 0;  // with the chosen landmark, else the most with any gated landmark
  double nis = -1.0;           // nu^T S^-1 nu of the sequential update that used it; -1: no update
  // SlamOptions::anchored_measurement: the (range_m, bearing_rad) the update used
  // in place of the observation's own; unset when it used its own.
  std::optional<Eigen::Vector2d> anchored_z;
  // ... and the covariance the update used with it (AnchoredCovariance); zero when unset.
  Eigen::Matrix2d anchored_covariance = Eigen::Matrix2d::Zero();
};

// A re-association with a landmark last seen more than loop_min_travel_m of travel ago.
struct LoopClosureEvent {
  int frame = -1;  // Update call index
  int landmark_id = -1;
  int observation_index = -1;   // into the frame's observations
  double mahalanobis_sq = 0.0;  // at gating time
  int descriptor_matches = 0;
  double travel_since_last_seen_m = 0.0;
  geometry::Pose2 pose_before;  // filter pose just before this observation's update
  geometry::Pose2 pose_after;   // ... just after it: the correction it caused
  Eigen::Matrix3d pose_covariance_before = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d pose_covariance_after = Eigen::Matrix3d::Zero();
};

struct UpdateSummary {
  int frame = -1;                            // Update call index, from 0
  std::vector<ObservationOutcome> outcomes;  // one per observation, same order
  std::vector<LoopClosureEvent> loop_closures;
  int associated = 0;
  int new_landmarks = 0;
};

}  // namespace salsa::slam
