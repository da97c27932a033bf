// SlamOptions: everything EkfSlam needs besides the noise model — association gates,
// descriptor matching, landmark creation, loop-closure and smoother bookkeeping.
#pragma once

#include <optional>
#include <string>

#include "core/slam/ekf_options.h"

namespace salsa::slam {

// What EkfSlam records at each Predict so that SmoothTrajectory can run afterwards.
enum class SmootherHistory {
  kNone,          // record nothing; Smooth() returns the filtered poses only
  kPoseMarginal,  // pose mean/cov and Jacobians: O(1) per Predict, approximate (see rts_smoother.h)
  kMapConditioned,  // plus the pose-on-map regression: O(n^3) per Predict, exact for the linearised
                    // model
};

struct SlamOptions {
  EkfOptions ekf;  // the odometry noise model (YAML: slam.ekf.*)

  // Data association (see data_association.h for the policy).
  double association_gate_chi2 = 9.21;  // squared Mahalanobis distance, chi2(2) at 0.99
  double new_landmark_gate_chi2 =
      25.0;  // squared Mahalanobis distance; beyond it for every landmark, a new one may start
  // Count of ratio-test matches a candidate needs (0: position only). A stereo
  // observation carries 40-300 matched rows; with the per-metre odometry noise the
  // position gate is wide, and 3 matches let a wrong poster in (96 association
  // errors and a 24 deg heading error on the default loop); 10 none.
  int min_descriptor_matches = 10;
  // An observation that no landmark takes still starts a new one, even inside the
  // association gate of some landmarks, when none of those has more than this many
  // descriptor matches with it: it is another object that happens to lie inside a
  // wide position gate (a poster beside a mapped one, or next to a landmark whose
  // position is still poorly known). -1: never inside the gate (the observation
  // does neither, kNoDescriptorMatch).
  int new_landmark_max_gated_matches = 1;
  // Tracking: a landmark last seen at most track_max_travel_m of odometry travel
  // ago needs only track_min_descriptor_matches matches (instead of
  // min_descriptor_matches), provided it is the only landmark inside the
  // observation's new-landmark gate. Seen that recently, the pose relative to it
  // is known as well as the last sighting left it, so the gate is tight; the 10
  // matches guard against a wrong poster inside the wide gate of a loop closure.
  // A region seen again a frame later often shares only 3-9 ratio-test matches
  // with the first view's rows (the object's scale changed as the robot
  // approached), and without this rule every one of those sightings is refused
  // (kNoDescriptorMatch) while the robot drifts. With anchored_spread_covariance,
  // over train apartments 0-29 at seed 1 and at seeds 2-3, and 30-59 at seed 1,
  // the ATE went 0.26 -> 0.20, 0.18 -> 0.14 and 0.24 -> 0.17 m; 5 instead of 3 and 0.5 or 2 m
  // instead of 1 measured alike (docs/TUNING.md, 2026-12-25 tracking). -1: off.
  int track_min_descriptor_matches = 3;
  double track_max_travel_m = 1.0;  // m of odometry travel since the landmark's last sighting
  double descriptor_ratio = 0.8;    // Lowe ratio: nearest / second-nearest L2 distance below this
  // A candidate whose observed point disagrees with the point its matched
  // keypoints imply for the landmark (keypoint_anchor.h) by more than this
  // (Δzᵀ R⁻¹ Δz, R the observation's covariance) is dropped: the region is a
  // part of the object (kOffAnchor). chi2(2) at 0.99. -1: off.
  double anchor_gate_chi2 = 9.21;
  // An associated observation whose rows pair with at least min_descriptor_matches
  // stored rows updates the filter with its anchored point (keypoint_anchor.h)
  // instead of its own: the point its matched keypoints put the landmark at, so a
  // region on a part of the object measures the landmark, not the part's centroid.
  // The pair is gated on the anchored point, with the observation's own
  // covariance (outside association_gate_chi2: kOffAnchor), and anchor_gate_chi2
  // is not applied to it. Rows stored from it keep their offsets from the
  // anchored point. With the scale below, over train apartments 30-59 (seed 1)
  // the ATE went 0.30 -> 0.24 m and the final heading 2.3 -> 1.7 deg; the shipped
  // loop's final heading 0.26 -> 0.13 deg (seeds 1-20; docs/TUNING.md, 2026-12-25
  // anchored measurements).
  bool anchored_measurement = true;
  // ... and the update's covariance is the observation's times this: the region's
  // covariance allows for the scatter of the region's own centroid (its boundary
  // and its offset from the keypoints' median), which the anchored point does
  // not share. 0.25 and 0.1 measured alike; 1 gave half the gain.
  double anchored_covariance_scale = 0.25;
  // ... plus the covariance of the median of the pairs' implied points, from
  // their spread (keypoint_anchor.h, AnchoredCovariance): a handful of keypoints
  // on a poster 6 m away, each with its own stereo range, scatter by decimetres,
  // and their median is worth less than the scaled region covariance says.
  // Without it, tracking's few-pair anchors made the filter over-confident and
  // a run of them at 6-8 m threw train apartment 8 from 3 to -19 deg.
  bool anchored_spread_covariance = true;

  // Landmark database.
  int max_descriptors_per_landmark = 64;     // rows kept per landmark
  int anchor_descriptors_per_landmark = 32;  // rows from the first sighting that are never evicted
  int min_new_landmark_descriptors = 3;      // rows an observation needs to start a landmark
  double min_new_landmark_range_m = 0.2;     // m: closer observations never start a landmark
  double max_new_landmark_range_m = 8.0;     // m: farther observations never start a landmark
  // An observation whose point (at the current pose estimate) lies within this
  // distance of an existing landmark's estimate never starts a landmark
  // (kTooClose): a region on part of a mapped object, seen with a biased bearing,
  // would otherwise become its duplicate (they lay 0.09-0.13 m from the first
  // landmark in the shipped loop). Over train apartments 0-59, 0.4 m (with 60 deg
  // below) takes the duplicates from 117 to 48, with no detectable change of the
  // trajectory (docs/TUNING.md, 2026-12-24 later). -1: off.
  double min_new_landmark_separation_m = 0.4;
  // ... counting only landmarks whose mean line of sight (over their sightings)
  // lies within this angle of the observation's: one seen from the other side of
  // a wall (a poster on its back) is another object. 180: every landmark.
  double separation_max_sight_angle_deg = 60.0;

  // Loop closure: a re-association with a landmark last seen more than this much
  // odometry travel ago.
  double loop_min_travel_m = 5.0;  // m of travelled distance

  SmootherHistory smoother_history = SmootherHistory::kMapConditioned;

  // Empty when valid; otherwise a message naming the first broken field.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::slam
