#include "core/slam/ekf_slam.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_set>

#include "core/slam/consistency.h"
#include "core/slam/descriptor_matching.h"
#include "core/slam/keypoint_anchor.h"

namespace salsa::slam {

EkfSlam::EkfSlam(const SlamOptions& options, const geometry::Pose2& initial_pose,
                 const Eigen::Matrix3d& initial_pose_cov)
    : options_(options),
      state_(EkfState::ForOptions(initial_pose, initial_pose_cov, options.ekf)),
      database_(options.max_descriptors_per_landmark, options.anchor_descriptors_per_landmark) {
  assert(!options_.Validate().has_value() && "invalid SlamOptions");
}

void EkfSlam::Predict(const geometry::OdometryIncrement& u) {
  const bool record = options_.smoother_history != SmootherHistory::kNone;
  const bool on_map = options_.smoother_history == SmootherHistory::kMapConditioned;
  PoseHistoryNode node;
  if (record) {
    node = on_map && !map_changed_ && !history_.empty()
               ? PropagateHistoryNode(history_.back(), state_)
               : MakeHistoryNode(state_, on_map);
  }
  const EkfState::PredictTerms t = state_.Predict(u, options_.ekf);
  if (record) {
    node.predicted_pose = state_.mean().head(state_.robot_dim());
    node.J_f_pose = t.J_f_robot;
    node.process_noise = t.process_noise;
    history_.push_back(std::move(node));
  }
  travel_m_ += std::abs(u.dtrans_m);
  ++predicts_;
  map_changed_ = false;
}

UpdateSummary EkfSlam::Update(std::span<const stereo::Observation> observations) {
  std::vector<AssociationProposal> proposals =
      AssociateObservations(state_, database_, observations, options_, travel_m_);
  return Apply(observations, proposals);
}

UpdateSummary EkfSlam::UpdateWithKnownAssociation(std::span<const stereo::Observation> observations,
                                                  std::span<const std::string> oracle_object_keys) {
  assert(observations.size() == oracle_object_keys.size());
  std::vector<AssociationProposal> proposals(observations.size());
  std::unordered_set<std::string> used;
  for (size_t i = 0; i < observations.size(); ++i) {
    const stereo::Observation& o = observations[i];
    const std::string& key = oracle_object_keys[i];
    ObservationOutcome& oc = proposals[i].outcome;
    if (!IsValidObservation(o)) {
      oc.decision = AssociationDecision::kInvalidMeasurement;
    } else if (key.empty()) {
      oc.decision = AssociationDecision::kNoOracleKey;
    } else if (!used.insert(key).second) {
      oc.decision = AssociationDecision::kLostConflict;
    } else if (auto it = oracle_landmarks_.find(key); it != oracle_landmarks_.end()) {
      oc.decision = AssociationDecision::kAssociated;
      oc.landmark_id = it->second;
      oc.mahalanobis_sq =
          state_.Innovate(it->second, MeasurementOf(o), o.covariance).mahalanobis_sq;
      DescriptorMatch m = MatchDescriptors(o.descriptors, database_[it->second].descriptors,
                                           options_.descriptor_ratio);
      oc.descriptor_matches = m.matches;
      if (options_.anchored_measurement) {
        const std::optional<Anchor> anchor =
            AnchorOf(o, m.landmark_row, database_[it->second].row_offsets_m,
                     state_.pose().theta_rad, std::max(options_.min_descriptor_matches, 1));
        if (anchor) {
          oc.anchored_z = RangeBearingOf(anchor->point_robot_m);
          oc.anchored_covariance =
              AnchoredCovariance(*anchor, o.covariance, options_.anchored_covariance_scale,
                                 options_.anchored_spread_covariance);
        }
      }
      proposals[i].observation_row_matched = std::move(m.observation_row_matched);
    } else if (o.range_m < options_.min_new_landmark_range_m ||
               o.range_m > options_.max_new_landmark_range_m) {
      oc.decision = AssociationDecision::kRangeOutOfBounds;
      used.erase(key);
    } else {
      oc.decision = AssociationDecision::kNewLandmark;
    }
  }
  UpdateSummary summary = Apply(observations, proposals);
  for (size_t i = 0; i < observations.size(); ++i) {
    const ObservationOutcome& oc = summary.outcomes[i];
    if (oc.decision == AssociationDecision::kNewLandmark) {
      oracle_landmarks_[oracle_object_keys[i]] = oc.landmark_id;
    }
  }
  return summary;
}

UpdateSummary EkfSlam::Apply(std::span<const stereo::Observation> observations,
                             std::vector<AssociationProposal>& proposals) {
  UpdateSummary summary;
  summary.frame = frame_;
  for (size_t i = 0; i < observations.size(); ++i) {
    ObservationOutcome& oc = proposals[i].outcome;
    if (oc.decision != AssociationDecision::kAssociated) continue;
    const stereo::Observation& o = observations[i];
    const Landmark& lm = database_[oc.landmark_id];
    const double since_m = travel_m_ - lm.last_seen_travel_m;
    const bool loop = since_m > options_.loop_min_travel_m;
    LoopClosureEvent event;
    if (loop) {
      event.pose_before = state_.pose();
      event.pose_covariance_before = state_.pose_covariance();
    }
    database_[oc.landmark_id].sight_sum += SightOf(state_.pose(), o);
    const Eigen::Vector2d z = oc.anchored_z ? *oc.anchored_z : MeasurementOf(o);
    const Eigen::Matrix2d R = oc.anchored_z ? oc.anchored_covariance : o.covariance;
    oc.nis = state_.Update(oc.landmark_id, z, R).mahalanobis_sq;
    database_.RecordSighting(oc.landmark_id, o.descriptors, proposals[i].observation_row_matched,
                             frame_, travel_m_, RowOffsets(o, PointOf(z), state_.pose().theta_rad));
    ++summary.associated;
    if (loop) {
      event.frame = frame_;
      event.landmark_id = oc.landmark_id;
      event.observation_index = static_cast<int>(i);
      event.mahalanobis_sq = oc.mahalanobis_sq;
      event.descriptor_matches = oc.descriptor_matches;
      event.travel_since_last_seen_m = since_m;
      event.pose_after = state_.pose();
      event.pose_covariance_after = state_.pose_covariance();
      summary.loop_closures.push_back(event);
      loop_closures_.push_back(event);
    }
  }
  for (size_t i = 0; i < observations.size(); ++i) {
    ObservationOutcome& oc = proposals[i].outcome;
    if (oc.decision != AssociationDecision::kNewLandmark) continue;
    const stereo::Observation& o = observations[i];
    const int index = state_.AddLandmark(MeasurementOf(o), o.covariance);
    const int id =
        database_.Add(o.descriptors, frame_, travel_m_, RowOffsets(o, state_.pose().theta_rad));
    assert(index == id);
    database_[id].sight_sum += SightOf(state_.pose(), o);
    oc.landmark_id = id;
    ++summary.new_landmarks;
  }
  if (summary.associated > 0 || summary.new_landmarks > 0) map_changed_ = true;
  summary.outcomes.reserve(proposals.size());
  for (AssociationProposal& p : proposals) summary.outcomes.push_back(p.outcome);
  ++frame_;
  return summary;
}

PoseTrack EkfSlam::Smooth() const {
  return SmoothTrajectory(history_, state_);
}

PoseTrack EkfSlam::FilteredTrack() const {
  PoseTrack out;
  out.poses.reserve(history_.size() + 1);
  out.covariances.reserve(history_.size() + 1);
  for (const PoseHistoryNode& h : history_) {
    out.poses.push_back({h.filtered_pose(0), h.filtered_pose(1), h.filtered_pose(2)});
    out.covariances.push_back(h.filtered_cov.topLeftCorner<3, 3>());
  }
  out.poses.push_back(state_.pose());
  out.covariances.push_back(state_.pose_covariance());
  return out;
}

double EkfSlam::PoseNees(const geometry::Pose2& truth) const {
  return slam::PoseNees(pose(), pose_covariance(), truth);
}

std::vector<LandmarkEstimate> EkfSlam::landmarks() const {
  std::vector<LandmarkEstimate> out;
  out.reserve(landmark_count());
  for (const Landmark& lm : database_.all()) {
    LandmarkEstimate e;
    e.id = lm.id;
    e.position_m = state_.landmark(lm.id);
    e.covariance = state_.landmark_covariance(lm.id);
    e.descriptor_count = lm.descriptors.rows;
    e.times_observed = lm.times_observed;
    e.first_seen_frame = lm.first_seen_frame;
    e.last_seen_frame = lm.last_seen_frame;
    out.push_back(e);
  }
  return out;
}

}  // namespace salsa::slam
