#include "core/slam/descriptor_matching.h"

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <limits>

namespace salsa::slam {
namespace {

using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::Map<const RowMatrixF, 0, Eigen::OuterStride<>> AsEigen(const cv::Mat& m) {
  assert(m.type() == CV_32F);
  return {m.ptr<float>(), m.rows, m.cols,
          Eigen::OuterStride<>(static_cast<Eigen::Index>(m.step1()))};
}

}  // namespace

DescriptorMatch MatchDescriptors(const cv::Mat& observation, const cv::Mat& landmark,
                                 double ratio) {
  DescriptorMatch result;
  result.observation_row_matched.assign(observation.rows, false);
  result.landmark_row.assign(observation.rows, -1);
  if (observation.rows < 2 || landmark.rows == 0) return result;
  assert(observation.cols == landmark.cols);

  const auto O = AsEigen(observation);
  const auto L = AsEigen(landmark);
  // Squared distances, landmark rows x observation rows.
  const Eigen::VectorXf o2 = O.rowwise().squaredNorm();
  const Eigen::VectorXf l2 = L.rowwise().squaredNorm();
  RowMatrixF D = -2.0f * (L * O.transpose());
  D.colwise() += l2;
  D.rowwise() += o2.transpose();

  const double ratio2 = ratio * ratio;
  std::vector<float> paired(observation.rows, std::numeric_limits<float>::infinity());
  for (Eigen::Index i = 0; i < D.rows(); ++i) {
    float best = std::numeric_limits<float>::infinity(), second = best;
    Eigen::Index best_j = -1;
    for (Eigen::Index j = 0; j < D.cols(); ++j) {
      const float d = std::max(D(i, j), 0.0f);
      if (d < best) {
        second = best;
        best = d;
        best_j = j;
      } else if (d < second) {
        second = d;
      }
    }
    if (best_j >= 0 && best < ratio2 * second) {
      result.observation_row_matched[best_j] = true;
      if (best < paired[best_j]) {
        paired[best_j] = best;
        result.landmark_row[best_j] = static_cast<int>(i);
      }
    }
  }
  for (bool m : result.observation_row_matched) result.matches += m ? 1 : 0;
  return result;
}

}  // namespace salsa::slam
