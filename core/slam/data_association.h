// Data association (PAPER_NOTES §5): decides, for every observation of one frame,
// which landmark it is, whether it starts a new one, or neither.
//
// Policy, all against the state before the frame's updates:
//  1. Candidates of observation i: landmarks j with d2(i, j) <= association_gate_chi2
//     (d2: squared Mahalanobis distance of the innovation, S = H P H^T + R) AND at
//     least min_descriptor_matches ratio-test descriptor matches (MatchDescriptors).
//     With track_min_descriptor_matches >= 0, a landmark last seen at most
//     track_max_travel_m of travel ago that is the only one with d2 <=
//     new_landmark_gate_chi2 needs only track_min_descriptor_matches (tracking).
//  2. Score of a candidate pair: more descriptor matches first, then smaller d2.
//  3. Conflicts (one observation per landmark per frame): pairs are taken greedily
//     in score order, skipping observations and landmarks already taken; an
//     observation whose candidates were all taken is kLostConflict.
//  4. An observation without a candidate starts a landmark only when d2 to every
//     landmark exceeds new_landmark_gate_chi2, its range lies within
//     [min_new_landmark_range_m, max_new_landmark_range_m] and it has at least
//     min_new_landmark_descriptors rows; otherwise it does neither
//     (kNoDescriptorMatch when some landmark was inside the association gate,
//     kAmbiguous when one was only inside the new-landmark gate) — unless
//     new_landmark_max_gated_matches >= 0 and no landmark inside the new-landmark
//     gate has more than that many descriptor matches with it: then the gates are
//     waived (it is another object) and only the range and row checks remain.
//     Last, with min_new_landmark_separation_m > 0, one whose point (at the pose
//     estimate) lies that close to the estimate of a landmark seen along lines of
//     sight whose mean lies within separation_max_sight_angle_deg of its own is
//     kTooClose.
//  5. With anchor_gate_chi2 > 0, a pair of step 1 whose observation and landmark
//     both carry row geometry is a candidate only when the observation's point
//     agrees with the landmark's anchored point (keypoint_anchor.h); an observation
//     that lost every candidate this way is kOffAnchor.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "core/slam/ekf_state.h"
#include "core/slam/landmark_database.h"
#include "core/slam/slam_options.h"
#include "core/slam/update_summary.h"
#include "core/stereo/observation.h"

namespace salsa::slam {

struct AssociationProposal {
  ObservationOutcome outcome;  // decision, landmark_id (-1 for kNewLandmark), d2, matches
  std::vector<bool> observation_row_matched;  // descriptor rows matched by the chosen landmark
};

// True when range is finite and > 0, bearing finite and the covariance finite,
// symmetric and positive definite.
bool IsValidObservation(const stereo::Observation& observation);

// z = (range_m, bearing_rad) of an observation.
inline Eigen::Vector2d MeasurementOf(const stereo::Observation& o) {
  return {o.range_m, o.bearing_rad};
}

// Unit vector of the world-frame line of sight to an observation from `pose`.
inline Eigen::Vector2d SightOf(const geometry::Pose2& pose, const stereo::Observation& o) {
  const double a = pose.theta_rad + o.bearing_rad;
  return {std::cos(a), std::sin(a)};
}

// One proposal per observation, same order. O(observations x landmarks) gating plus
// descriptor matching against the gated landmarks only. travel_m: the odometry
// distance travelled so far (the landmarks' last_seen_travel_m are on its scale).
std::vector<AssociationProposal> AssociateObservations(
    const EkfState& state, const LandmarkDatabase& database,
    std::span<const stereo::Observation> observations, const SlamOptions& options, double travel_m);

}  // namespace salsa::slam
