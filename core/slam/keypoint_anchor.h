// Keypoint anchors: where a landmark's stored keypoints say its point is, to tell
// a view of the whole object from a view of a part of it.
//
// When a row is stored, its keypoint's world-frame offset from the observation's
// point is kept (RowOffsets). A later observation whose rows match stored rows
// implies a point for the landmark from each pair: q_k - R(θ)ᵀ o_l (q_k the
// observation row's robot-frame point, o_l the stored row's offset, θ the robot's
// heading); the component-wise median of these is the anchored point
// (AnchoredPoint). A detector region that covers only a part of the object (the
// refrigerator's door panel, say, when the robot is too close for the whole
// object to be in view) has its own point several degrees off the landmark's,
// while its keypoints still match: the disagreement between the observation's
// point and the anchored point shows it (AnchorDisagreementChi2).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/stereo/observation.h"

namespace salsa::slam {

// World-frame offsets R(θ)(q_k - p) of every row point q_k of the observation from
// its point p = (range cos bearing, range sin bearing); empty when the observation
// has no row points.
std::vector<Eigen::Vector2d> RowOffsets(const stereo::Observation& observation, double heading_rad);

// The same, from a given robot-frame point p instead of the observation's.
std::vector<Eigen::Vector2d> RowOffsets(const stereo::Observation& observation,
                                        const Eigen::Vector2d& point_robot_m, double heading_rad);

// (range, bearing) of a robot-frame point, and back.
Eigen::Vector2d RangeBearingOf(const Eigen::Vector2d& point_robot_m);
Eigen::Vector2d PointOf(const Eigen::Vector2d& range_bearing);

// The robot-frame anchored point: component-wise median over the observation rows
// paired with a stored row (landmark_row[k] >= 0) of q_k - R(θ)ᵀ o_l. nullopt when
// either side has no row geometry or fewer than min_pairs rows are paired.
std::optional<Eigen::Vector2d> AnchoredPoint(
    const stereo::Observation& observation, const std::vector<int>& landmark_row,
    const std::vector<Eigen::Vector2d>& landmark_row_offsets_m, double heading_rad, int min_pairs);

// The anchored point with the spread of the points its pairs imply.
struct Anchor {
  Eigen::Vector2d point_robot_m = Eigen::Vector2d::Zero();  // the component-wise median
  Eigen::Matrix2d spread_m2 = Eigen::Matrix2d::Zero();  // sample covariance of the implied points
  int pairs = 0;
};
std::optional<Anchor> AnchorOf(const stereo::Observation& observation,
                               const std::vector<int>& landmark_row,
                               const std::vector<Eigen::Vector2d>& landmark_row_offsets_m,
                               double heading_rad, int min_pairs);

// The (range, bearing) covariance of an update with the anchored point:
// scale * observation_cov, and with from_spread the covariance of the median of
// the anchor's pairs added, (π/2) J spread Jᵀ / pairs (J the Jacobian of
// RangeBearingOf at the point; π/2 the median's variance over the mean's for
// Gaussian points). A few pairs of keypoints far away, whose own stereo ranges
// scatter by decimetres, then weigh what they are worth. With from_spread and
// fewer than 3 pairs (no spread to speak of) it is observation_cov itself.
Eigen::Matrix2d AnchoredCovariance(const Anchor& anchor, const Eigen::Matrix2d& observation_cov,
                                   double scale, bool from_spread);

// Δzᵀ R⁻¹ Δz, Δz = (range, bearing) of the observation minus that of the anchored
// point (bearing wrapped), R the observation's covariance.
double AnchorDisagreementChi2(const stereo::Observation& observation,
                              const Eigen::Vector2d& anchored_robot_m);

}  // namespace salsa::slam
