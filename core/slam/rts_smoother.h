// Rauch–Tung–Striebel smoothing of the pose chain recorded by EkfSlam, so that a
// loop-closure correction at the end reaches every earlier pose (Fig. 18: the map
// rebuilt from the smoothed track loses the doubled wall).
//
// Node k is the filtered estimate just before Predict k+1 (after every update since
// Predict k); node 0 is the initial pose; the last node is the current estimate.
//
// Model. The map m is static, so the EKF state at step k is (x_k, m) with
// x_{k+1} = f(x_k, u) + w, w ~ N(0, Fu Q Fu^T). Future measurements depend on x_k only
// through (x_{k+1}, m), so the exact (linearised) backward step conditions x_k on
// both, given the filtered joint at k:
//   B   = P_xm P_mm^-1                    regression of the pose on the map at k
//   Sc  = P_xx - B P_mx                   pose covariance given the map
//   mu  = x_k|k + B (m_N - m_k|k)         pose given the final map
//   A   = Sc Fx^T (Fx Sc Fx^T + Qs)^-1    RTS gain given the map
//   x_k|N = mu + A (x_{k+1|N} - x_{k+1|k} - Fx (mu - x_k|k))
// and the smoothed joint covariance of (x_k, m) follows from the linear map
// x_k = A x_{k+1} + (I - A Fx) B m + noise(Sc - A Fx Sc). Landmarks started after
// step k are independent of x_k a priori and drop out. The smoothed map is the final
// filtered map (exact: it is static).
//
// x is the robot block of the state (the pose, and the odometry bias when the filter
// estimates it: the bias is static up to its random walk, so it is smoothed with the
// pose as one Markov chain); the returned track holds its pose part.
//
// With SmootherHistory::kPoseMarginal, B is not recorded (empty): this is the plain
// pose-marginal RTS on the filtered pose covariances. It ignores that the map ties
// non-adjacent poses together (the correlation that a re-observed landmark carries
// back), so it under-uses a loop closure but is O(1) per Predict; the correction of
// the final pose still propagates back through the chain of gains.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/slam/ekf_state.h"

namespace salsa::slam {

// What EkfSlam records at each Predict (at its start: the filtered estimate of node k).
struct PoseHistoryNode {
  Eigen::VectorXd filtered_pose;    // x_k|k: the robot block (robot_dim rows)
  Eigen::MatrixXd filtered_cov;     // P_xx at k
  Eigen::VectorXd predicted_pose;   // x_{k+1|k} = f(x_k|k, u)
  Eigen::MatrixXd J_f_pose;         // Fx at x_k|k (d f / d robot block)
  Eigen::MatrixXd process_noise;    // Fu Q Fu^T (and the bias random walk)
  Eigen::MatrixXd map_regression;   // B, robot_dim x 2L_k (empty for pose-marginal)
  Eigen::VectorXd map_mean;         // m_k|k, 2L_k (empty for pose-marginal)
  Eigen::MatrixXd conditional_cov;  // Sc (= filtered_cov for pose-marginal)
};

// Fills a node from the state just before a prediction. condition_on_map: O(n^3)
// (a Cholesky solve with P_mm).
PoseHistoryNode MakeHistoryNode(const EkfState& state, bool condition_on_map);

// The same node in O(n) when nothing but `previous`'s prediction happened since it
// was made (no update, no new landmark): P_mm is unchanged and P_xm became Fx P_xm,
// so B' = Fx B and Sc' = Fx Sc Fx^T + Qs. Its predicted_pose, J_f_pose and
// process_noise are left for the caller, as with MakeHistoryNode.
PoseHistoryNode PropagateHistoryNode(const PoseHistoryNode& previous, const EkfState& state);

// A pose per node with its 3x3 covariance (x, y, theta): filtered or smoothed.
struct PoseTrack {
  std::vector<geometry::Pose2> poses;        // node 0 (initial) .. node K (current)
  std::vector<Eigen::Matrix3d> covariances;  // same indexing
};

// Smooths the chain. `history` holds one node per Predict whose predicted_pose,
// J_f_pose and process_noise are those of that Predict; `final_state` is the current
// filter. Returns history.size() + 1 poses.
PoseTrack SmoothTrajectory(const std::vector<PoseHistoryNode>& history,
                           const EkfState& final_state);

}  // namespace salsa::slam
