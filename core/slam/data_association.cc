#include "core/slam/data_association.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/geometry/angles.h"
#include "core/slam/descriptor_matching.h"
#include "core/slam/keypoint_anchor.h"
#include "core/slam/observation_model.h"

namespace salsa::slam {
namespace {

struct Candidate {
  int observation = -1;
  int landmark = -1;
  int matches = 0;
  double mahalanobis_sq = 0.0;
  std::vector<bool> rows;
  std::optional<Eigen::Vector2d> anchored_z;
  Eigen::Matrix2d anchored_covariance = Eigen::Matrix2d::Zero();
};

bool BetterScore(const Candidate& a, const Candidate& b) {
  if (a.matches != b.matches) return a.matches > b.matches;
  if (a.mahalanobis_sq != b.mahalanobis_sq) return a.mahalanobis_sq < b.mahalanobis_sq;
  return std::pair(a.observation, a.landmark) < std::pair(b.observation, b.landmark);
}

// Euclidean distance from the observation's point, at the current pose estimate,
// to the nearest landmark estimate whose mean line of sight lies within
// max_sight_angle_rad of the observation's (any landmark without sightings
// counts); infinity when none.
double NearestLandmarkDistance(const EkfState& state, const LandmarkDatabase& database,
                               const stereo::Observation& o, double max_sight_angle_rad) {
  const Eigen::Vector2d point = InverseObservation(state.pose(), MeasurementOf(o));
  const Eigen::Vector2d sight = SightOf(state.pose(), o);
  const double min_cos = std::cos(max_sight_angle_rad);
  double nearest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < state.landmark_count(); ++j) {
    const Eigen::Vector2d& seen = database[j].sight_sum;
    const double norm = seen.norm();
    if (norm > 0.0 && sight.dot(seen) < min_cos * norm) continue;  // seen from another side
    nearest = std::min(nearest, (state.landmark(j) - point).norm());
  }
  return nearest;
}

}  // namespace

bool IsValidObservation(const stereo::Observation& o) {
  if (!std::isfinite(o.range_m) || o.range_m <= 0.0 || !std::isfinite(o.bearing_rad)) return false;
  const Eigen::Matrix2d& R = o.covariance;
  if (!R.allFinite() || std::abs(R(0, 1) - R(1, 0)) > 1e-9 * (1.0 + R.cwiseAbs().maxCoeff())) {
    return false;
  }
  return R.llt().info() == Eigen::Success && R(0, 0) > 0.0 && R(1, 1) > 0.0;
}

std::vector<AssociationProposal> AssociateObservations(
    const EkfState& state, const LandmarkDatabase& database,
    std::span<const stereo::Observation> observations, const SlamOptions& options,
    double travel_m) {
  const int n_obs = static_cast<int>(observations.size());
  const int n_lm = state.landmark_count();
  std::vector<AssociationProposal> out(n_obs);
  std::vector<Candidate> candidates;
  std::vector<bool> in_association_gate(n_obs, false);

  const bool distinct_may_start = options.new_landmark_max_gated_matches >= 0;
  // An anchored measurement is gated on the anchored point, so a region on a part
  // of the object, off by more than the association gate, still counts.
  const bool anchored_mode = options.anchored_measurement;
  std::vector<int> near_matches(n_obs,
                                0);  // most matches with a landmark inside the new-landmark gate
  std::vector<bool> off_anchor(n_obs, false);
  const double heading = state.pose().theta_rad;
  const bool tracking = options.track_min_descriptor_matches >= 0;
  std::vector<double> d2s(n_lm);

  for (int i = 0; i < n_obs; ++i) {
    const stereo::Observation& o = observations[i];
    ObservationOutcome& oc = out[i].outcome;
    if (!IsValidObservation(o)) {
      oc.decision = AssociationDecision::kInvalidMeasurement;
      continue;
    }
    const Eigen::Vector2d z = MeasurementOf(o);
    double min_d2 = std::numeric_limits<double>::infinity();
    int near_count = 0;
    for (int j = 0; j < n_lm; ++j) {
      d2s[j] = state.Innovate(j, z, o.covariance).mahalanobis_sq;
      min_d2 = std::min(min_d2, d2s[j]);
      if (d2s[j] <= options.new_landmark_gate_chi2) ++near_count;
    }
    for (int j = 0; j < n_lm; ++j) {
      const double d2 = d2s[j];
      const bool gated = d2 <= options.association_gate_chi2;
      const bool near = d2 <= options.new_landmark_gate_chi2;
      if (!gated && !((distinct_may_start || anchored_mode) && near)) continue;
      DescriptorMatch m =
          MatchDescriptors(o.descriptors, database[j].descriptors, options.descriptor_ratio);
      near_matches[i] = std::max(near_matches[i], m.matches);
      if (!gated && !anchored_mode) continue;
      if (gated) {
        in_association_gate[i] = true;
        oc.descriptor_matches = std::max(oc.descriptor_matches, m.matches);
      }
      const bool tracked = tracking && near && near_count == 1 &&
                           travel_m - database[j].last_seen_travel_m <= options.track_max_travel_m;
      const int needed =
          tracked ? options.track_min_descriptor_matches : options.min_descriptor_matches;
      if (m.matches < needed) continue;
      std::optional<Eigen::Vector2d> anchored_z;
      Eigen::Matrix2d anchored_covariance = Eigen::Matrix2d::Zero();
      double pair_d2 = d2;
      if (anchored_mode || options.anchor_gate_chi2 > 0.0) {
        const std::optional<Anchor> anchor =
            AnchorOf(o, m.landmark_row, database[j].row_offsets_m, heading, std::max(needed, 1));
        if (anchor && anchored_mode) {
          anchored_z = RangeBearingOf(anchor->point_robot_m);
          anchored_covariance =
              AnchoredCovariance(*anchor, o.covariance, options.anchored_covariance_scale,
                                 options.anchored_spread_covariance);
          // Gated with the observation's own covariance: the scale is for the
          // update's weight; the gate keeps its meaning.
          pair_d2 = state.Innovate(j, *anchored_z, o.covariance).mahalanobis_sq;
          if (pair_d2 > options.association_gate_chi2) {
            if (gated) off_anchor[i] = true;
            continue;
          }
          in_association_gate[i] = true;
          oc.descriptor_matches = std::max(oc.descriptor_matches, m.matches);
        } else if (!gated) {
          continue;
        } else if (anchor &&
                   AnchorDisagreementChi2(o, anchor->point_robot_m) > options.anchor_gate_chi2) {
          off_anchor[i] = true;
          continue;
        }
      }
      candidates.push_back({i, j, m.matches, pair_d2, std::move(m.observation_row_matched),
                            anchored_z, anchored_covariance});
    }
    oc.mahalanobis_sq = n_lm > 0 ? min_d2 : -1.0;
    oc.decision = AssociationDecision::kLostConflict;  // provisional, resolved below
  }

  std::sort(candidates.begin(), candidates.end(), BetterScore);
  std::vector<bool> obs_taken(n_obs, false), lm_taken(n_lm, false), had_candidate(n_obs, false);
  for (const Candidate& c : candidates) had_candidate[c.observation] = true;
  for (Candidate& c : candidates) {
    if (obs_taken[c.observation] || lm_taken[c.landmark]) continue;
    obs_taken[c.observation] = lm_taken[c.landmark] = true;
    ObservationOutcome& oc = out[c.observation].outcome;
    oc.decision = AssociationDecision::kAssociated;
    oc.landmark_id = c.landmark;
    oc.mahalanobis_sq = c.mahalanobis_sq;
    oc.descriptor_matches = c.matches;
    oc.anchored_z = c.anchored_z;
    oc.anchored_covariance = c.anchored_covariance;
    out[c.observation].observation_row_matched = std::move(c.rows);
  }

  for (int i = 0; i < n_obs; ++i) {
    ObservationOutcome& oc = out[i].outcome;
    if (oc.decision != AssociationDecision::kLostConflict || had_candidate[i]) continue;
    const stereo::Observation& o = observations[i];
    // Another object: no landmark near it looks like it.
    const bool distinct =
        distinct_may_start && near_matches[i] <= options.new_landmark_max_gated_matches;
    if (off_anchor[i]) {
      oc.decision = AssociationDecision::kOffAnchor;
    } else if (in_association_gate[i] && !distinct) {
      oc.decision = AssociationDecision::kNoDescriptorMatch;
    } else if (n_lm > 0 && oc.mahalanobis_sq <= options.new_landmark_gate_chi2 && !distinct) {
      oc.decision = AssociationDecision::kAmbiguous;
    } else if (o.range_m < options.min_new_landmark_range_m ||
               o.range_m > options.max_new_landmark_range_m) {
      oc.decision = AssociationDecision::kRangeOutOfBounds;
    } else if (o.descriptors.rows < options.min_new_landmark_descriptors) {
      oc.decision = AssociationDecision::kTooFewDescriptors;
    } else if (options.min_new_landmark_separation_m > 0.0 &&
               NearestLandmarkDistance(state, database, o,
                                       geometry::DegToRad(options.separation_max_sight_angle_deg)) <
                   options.min_new_landmark_separation_m) {
      oc.decision = AssociationDecision::kTooClose;
    } else {
      oc.decision = AssociationDecision::kNewLandmark;
    }
  }
  return out;
}

}  // namespace salsa::slam
