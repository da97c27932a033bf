#include "core/slam/rts_smoother.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cassert>

#include "core/geometry/angles.h"

namespace salsa::slam {
namespace {

using geometry::WrapAngle;

// a - b for robot blocks: the heading (row 2) wrapped.
Eigen::VectorXd RobotDelta(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d = a - b;
  d(2) = WrapAngle(d(2));
  return d;
}

Eigen::MatrixXd Sym(const Eigen::MatrixXd& m) {
  return 0.5 * (m + m.transpose());
}

}  // namespace

PoseHistoryNode MakeHistoryNode(const EkfState& state, bool condition_on_map) {
  const Eigen::VectorXd& X = state.mean();
  const Eigen::MatrixXd& P = state.covariance();
  const int r = state.robot_dim();
  PoseHistoryNode node;
  node.filtered_pose = X.head(r);
  node.filtered_cov = P.topLeftCorner(r, r);
  node.conditional_cov = node.filtered_cov;
  const Eigen::Index m = X.size() - r;
  if (condition_on_map && m > 0) {
    // P_mm is positive definite (every landmark was initialised with R > 0); LDLT
    // only if rounding says otherwise.
    const Eigen::LLT<Eigen::MatrixXd> llt(P.bottomRightCorner(m, m));
    node.map_regression =
        (llt.info() == Eigen::Success
             ? Eigen::MatrixXd(llt.solve(P.bottomLeftCorner(m, r)))
             : Eigen::MatrixXd(P.bottomRightCorner(m, m).ldlt().solve(P.bottomLeftCorner(m, r))))
            .transpose();
    node.map_mean = X.tail(m);
    node.conditional_cov = Sym(node.filtered_cov - node.map_regression * P.bottomLeftCorner(m, r));
  }
  return node;
}

PoseHistoryNode PropagateHistoryNode(const PoseHistoryNode& previous, const EkfState& state) {
  const int r = state.robot_dim();
  PoseHistoryNode node;
  node.filtered_pose = state.mean().head(r);
  node.filtered_cov = state.covariance().topLeftCorner(r, r);
  const Eigen::MatrixXd& F = previous.J_f_pose;
  node.map_mean = previous.map_mean;
  if (previous.map_regression.cols() > 0) {
    node.map_regression = F * previous.map_regression;
    node.conditional_cov =
        Sym(F * previous.conditional_cov * F.transpose() + previous.process_noise);
  } else {  // no map yet (or pose-marginal): nothing to regress on; F * (0 x 0) is no product
    node.conditional_cov = node.filtered_cov;
  }
  return node;
}

PoseTrack SmoothTrajectory(const std::vector<PoseHistoryNode>& history,
                           const EkfState& final_state) {
  const Eigen::Index K = static_cast<Eigen::Index>(history.size());
  const Eigen::VectorXd& X = final_state.mean();
  const Eigen::MatrixXd& P = final_state.covariance();
  const int r = final_state.robot_dim();
  const Eigen::Index m_all = X.size() - r;
  const Eigen::VectorXd m_final = X.tail(m_all);
  const Eigen::MatrixXd P_mm = P.bottomRightCorner(m_all, m_all);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(r, r);

  std::vector<Eigen::VectorXd> mean(K + 1);
  std::vector<Eigen::MatrixXd> cov(K + 1);
  mean[K] = X.head(r);
  cov[K] = P.topLeftCorner(r, r);
  Eigen::MatrixXd cross = P.topRightCorner(r, m_all);  // smoothed Cov(x_{k+1}, m)

  for (Eigen::Index k = K - 1; k >= 0; --k) {
    const PoseHistoryNode& h = history[k];
    const Eigen::Index m = h.map_regression.cols();
    assert(m <= m_all);
    const Eigen::MatrixXd& F = h.J_f_pose;
    const Eigen::MatrixXd& Sc = h.conditional_cov;
    assert(F.rows() == r && Sc.rows() == r);

    Eigen::VectorXd mu = h.filtered_pose;
    if (m > 0) mu += h.map_regression * (m_final.head(m) - h.map_mean);
    const Eigen::MatrixXd pred_cov = Sym(F * Sc * F.transpose() + h.process_noise);
    const Eigen::MatrixXd A =
        Sc * F.transpose() *
        Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(pred_cov).pseudoInverse();
    const Eigen::VectorXd pred_mean = h.predicted_pose + F * (mu - h.filtered_pose);
    mean[k] = mu + A * RobotDelta(mean[k + 1], pred_mean);
    mean[k](2) = WrapAngle(mean[k](2));

    // x_k = A x_{k+1} + G m + noise(Sc - A F Sc), G = (I - A F) B.
    const Eigen::MatrixXd noise = Sym(Sc - A * F * Sc);
    Eigen::MatrixXd c = A * cov[k + 1] * A.transpose() + noise;
    Eigen::MatrixXd next_cross = A * cross.leftCols(m);
    if (m > 0) {
      const Eigen::MatrixXd G = (I - A * F) * h.map_regression;
      const Eigen::MatrixXd GPmm = G * P_mm.topLeftCorner(m, m);
      const Eigen::MatrixXd AxG = A * cross.leftCols(m) * G.transpose();
      c += AxG + AxG.transpose() + GPmm * G.transpose();
      next_cross += GPmm;
    }
    cov[k] = Sym(c);
    cross = std::move(next_cross);
  }

  PoseTrack out;
  out.poses.reserve(K + 1);
  out.covariances.reserve(K + 1);
  for (const Eigen::VectorXd& v : mean) out.poses.push_back({v(0), v(1), v(2)});
  for (const Eigen::MatrixXd& c : cov) out.covariances.push_back(c.topLeftCorner<3, 3>());
  return out;
}

}  // namespace salsa::slam
