#include "core/slam/rts_smoother.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cassert>

#include "core/geometry/angles.h"

namespace salsa::slam {
namespace {

using geometry::WrapAngle;

Eigen::Vector3d PoseDelta(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {a(0) - b(0), a(1) - b(1), WrapAngle(a(2) - b(2))};
}

Eigen::Matrix3d Sym(const Eigen::Matrix3d& m) { return 0.5 * (m + m.transpose()); }

}  // namespace

PoseHistoryNode MakeHistoryNode(const EkfState& state, bool condition_on_map) {
  const Eigen::VectorXd& X = state.mean();
  const Eigen::MatrixXd& P = state.covariance();
  PoseHistoryNode node;
  node.filtered_pose = X.head<3>();
  node.filtered_cov = P.topLeftCorner<3, 3>();
  node.conditional_cov = node.filtered_cov;
  const Eigen::Index m = X.size() - 3;
  if (condition_on_map && m > 0) {
    // P_mm is positive definite (every landmark was initialised with R > 0); LDLT
    // only if rounding says otherwise.
    const Eigen::LLT<Eigen::MatrixXd> llt(P.bottomRightCorner(m, m));
    node.map_regression =
        (llt.info() == Eigen::Success
             ? Eigen::MatrixXd(llt.solve(P.bottomLeftCorner(m, 3)))
             : Eigen::MatrixXd(P.bottomRightCorner(m, m).ldlt().solve(P.bottomLeftCorner(m, 3))))
            .transpose();
    node.map_mean = X.tail(m);
    node.conditional_cov =
        Sym(node.filtered_cov - node.map_regression * P.bottomLeftCorner(m, 3));
  }
  return node;
}

PoseHistoryNode PropagateHistoryNode(const PoseHistoryNode& previous, const EkfState& state) {
  PoseHistoryNode node;
  node.filtered_pose = state.mean().head<3>();
  node.filtered_cov = state.pose_covariance();
  const Eigen::Matrix3d& F = previous.J_f_pose;
  node.map_mean = previous.map_mean;
  if (previous.map_regression.cols() > 0) {
    node.map_regression = F * previous.map_regression;
    node.conditional_cov = Sym(F * previous.conditional_cov * F.transpose() + previous.process_noise);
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
  const Eigen::Index m_all = X.size() - 3;
  const Eigen::VectorXd m_final = X.tail(m_all);
  const Eigen::MatrixXd P_mm = P.bottomRightCorner(m_all, m_all);

  std::vector<Eigen::Vector3d> mean(K + 1);
  std::vector<Eigen::Matrix3d> cov(K + 1);
  mean[K] = X.head<3>();
  cov[K] = P.topLeftCorner<3, 3>();
  Eigen::MatrixXd cross = P.topRightCorner(3, m_all);  // smoothed Cov(x_{k+1}, m)

  for (Eigen::Index k = K - 1; k >= 0; --k) {
    const PoseHistoryNode& h = history[k];
    const Eigen::Index m = h.map_regression.cols();
    assert(m <= m_all);
    const Eigen::Matrix3d& F = h.J_f_pose;
    const Eigen::Matrix3d& Sc = h.conditional_cov;

    Eigen::Vector3d mu = h.filtered_pose;
    if (m > 0) mu += h.map_regression * (m_final.head(m) - h.map_mean);
    const Eigen::Matrix3d pred_cov = Sym(F * Sc * F.transpose() + h.process_noise);
    const Eigen::Matrix3d A =
        Sc * F.transpose() * Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix3d>(pred_cov).pseudoInverse();
    const Eigen::Vector3d pred_mean = h.predicted_pose + F * (mu - h.filtered_pose);
    mean[k] = mu + A * PoseDelta(mean[k + 1], pred_mean);
    mean[k](2) = WrapAngle(mean[k](2));

    // x_k = A x_{k+1} + G m + noise(Sc - A F Sc), G = (I - A F) B.
    const Eigen::Matrix3d noise = Sym(Sc - A * F * Sc);
    Eigen::Matrix3d c = A * cov[k + 1] * A.transpose() + noise;
    Eigen::MatrixXd next_cross = A * cross.leftCols(m);
    if (m > 0) {
      const Eigen::MatrixXd G = (Eigen::Matrix3d::Identity() - A * F) * h.map_regression;
      const Eigen::MatrixXd GPmm = G * P_mm.topLeftCorner(m, m);
      const Eigen::Matrix3d AxG = A * cross.leftCols(m) * G.transpose();
      c += AxG + AxG.transpose() + GPmm * G.transpose();
      next_cross += GPmm;
    }
    cov[k] = Sym(c);
    cross = std::move(next_cross);
  }

  PoseTrack out;
  out.poses.reserve(K + 1);
  out.covariances = std::move(cov);
  for (const Eigen::Vector3d& v : mean) out.poses.push_back({v(0), v(1), v(2)});
  return out;
}

}  // namespace salsa::slam
