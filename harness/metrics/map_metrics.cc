#include "harness/metrics/map_metrics.h"

#include <Eigen/Eigenvalues>
#include <cassert>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "core/options_message.h"

namespace salsa::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

cv::Mat Dilate(const cv::Mat& mask, int r) {
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
  return out;
}

struct SideResult {
  bool assessable = false;
  bool doubled = false;
};

SideResult ProbeSide(const cv::Mat& built, const cv::Mat& truth, const cv::Mat& near_truth, int row,
                     int col, double nx, double ny, const DoubledWallOptions& o) {
  const auto cell = [&](int k, int* r, int* c) {
    *c = static_cast<int>(std::lround(col + k * nx));
    *r = static_cast<int>(std::lround(row + k * ny));
    return *r >= 0 && *c >= 0 && *r < truth.rows && *c < truth.cols;
  };
  // Walk through the truth wall to its surface on this side.
  int k = 0;  // steps to the surface cell on this side
  while (true) {
    int r1, c1;
    if (!cell(k + 1, &r1, &c1)) return {};
    if (truth.at<uchar>(r1, c1) == 0) break;
    ++k;
  }
  SideResult out;
  for (int j = 1; j <= o.max_offset_cells; ++j) {
    int rj, cj;
    if (!cell(k + j, &rj, &cj)) return {};
    if (truth.at<uchar>(rj, cj) != 0) return {};
    if (j < o.min_offset_cells) continue;
    if (near_truth.at<uchar>(rj, cj) != 0) return {};  // runs along other real structure
    if (built.at<uchar>(rj, cj) != 0) out.doubled = true;
  }
  out.assessable = true;
  return out;
}

struct WindowMoments {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
};

// Sums over the truth cells 8-connected to (row, col) without leaving the
// (2w+1)^2 window centred on it; positions relative to (row, col).
WindowMoments ConnectedMoments(const cv::Mat& truth, int row, int col, int w,
                               std::vector<std::pair<int, int>>* stack,
                               std::vector<uchar>* visited) {
  const int side = 2 * w + 1;
  visited->assign(static_cast<size_t>(side) * side, 0);
  stack->clear();
  stack->push_back({0, 0});
  (*visited)[static_cast<size_t>(w) * side + w] = 1;
  WindowMoments mo;
  while (!stack->empty()) {
    const auto [dy, dx] = stack->back();
    stack->pop_back();
    mo.n += 1.0;
    mo.sx += dx;
    mo.sy += dy;
    mo.sxx += dx * dx;
    mo.syy += dy * dy;
    mo.sxy += dx * dy;
    for (int ey = -1; ey <= 1; ++ey) {
      for (int ex = -1; ex <= 1; ++ex) {
        const int ny = dy + ey, nx = dx + ex;
        if (std::abs(ny) > w || std::abs(nx) > w) continue;
        const int r = row + ny, c = col + nx;
        if (r < 0 || c < 0 || r >= truth.rows || c >= truth.cols) continue;
        uchar& seen = (*visited)[static_cast<size_t>(ny + w) * side + (nx + w)];
        if (seen || truth.at<uchar>(r, c) == 0) continue;
        seen = 1;
        stack->push_back({ny, nx});
      }
    }
  }
  return mo;
}

}  // namespace

cv::Mat OccupiedMask(const cv::Mat& ros_image) {
  assert(ros_image.type() == CV_8UC1);
  cv::Mat mask;
  cv::compare(ros_image, 0, mask, cv::CMP_EQ);
  return mask;
}

OccupancyMetrics ComputeOccupancyMetrics(const cv::Mat& built_occupied,
                                         const cv::Mat& truth_occupied, int tolerance_cells) {
  assert(built_occupied.type() == CV_8UC1 && truth_occupied.type() == CV_8UC1);
  assert(built_occupied.size() == truth_occupied.size());
  assert(tolerance_cells >= 0);
  const cv::Mat built = built_occupied != 0;
  const cv::Mat truth = truth_occupied != 0;
  OccupancyMetrics m;
  m.built_occupied_cells = cv::countNonZero(built);
  m.truth_occupied_cells = cv::countNonZero(truth);
  const int true_positive = cv::countNonZero(built & Dilate(truth, tolerance_cells));
  const int recalled = cv::countNonZero(truth & Dilate(built, tolerance_cells));
  m.precision = m.built_occupied_cells > 0
                    ? static_cast<double>(true_positive) / m.built_occupied_cells
                    : kNaN;
  m.recall =
      m.truth_occupied_cells > 0 ? static_cast<double>(recalled) / m.truth_occupied_cells : kNaN;
  return m;
}

std::optional<std::string> DoubledWallOptions::Validate() const {
  if (min_offset_cells < 1) {
    return core::WithValue("min_offset_cells must be >= 1", min_offset_cells);
  }
  if (max_offset_cells < min_offset_cells) {
    return core::WithValue("max_offset_cells must be >= min_offset_cells", max_offset_cells);
  }
  if (normal_window_radius_cells < 1) {
    return core::WithValue("normal_window_radius_cells must be >= 1", normal_window_radius_cells);
  }
  if (!(max_eigen_ratio >= 0.0 && max_eigen_ratio <= 1.0)) {
    return core::WithValue("max_eigen_ratio must be in [0, 1]", max_eigen_ratio);
  }
  return std::nullopt;
}

DoubledWallMetrics ComputeDoubledWall(const cv::Mat& built_occupied, const cv::Mat& truth_occupied,
                                      const DoubledWallOptions& o) {
  assert(built_occupied.type() == CV_8UC1 && truth_occupied.type() == CV_8UC1);
  assert(built_occupied.size() == truth_occupied.size());
  assert(!o.Validate());
  const cv::Mat& built = built_occupied;
  const cv::Mat& truth = truth_occupied;
  const cv::Mat near_truth = Dilate(truth != 0, 1);
  const int w = o.normal_window_radius_cells;
  DoubledWallMetrics m;
  std::vector<std::pair<int, int>> stack;
  std::vector<uchar> visited;
  for (int row = 0; row < truth.rows; ++row) {
    for (int col = 0; col < truth.cols; ++col) {
      if (truth.at<uchar>(row, col) == 0) continue;
      // Wall direction from the covariance of the truth cells connected to
      // this one inside the window (so a parallel wall nearby does not blur it).
      const WindowMoments mo = ConnectedMoments(truth, row, col, w, &stack, &visited);
      const double n = mo.n, sx = mo.sx, sy = mo.sy, sxx = mo.sxx, syy = mo.syy, sxy = mo.sxy;
      if (n < 3.0) continue;
      Eigen::Matrix2d cov;
      cov << sxx / n - (sx / n) * (sx / n), sxy / n - (sx / n) * (sy / n),
          sxy / n - (sx / n) * (sy / n), syy / n - (sy / n) * (sy / n);
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
      const double l_min = eig.eigenvalues()(0), l_max = eig.eigenvalues()(1);
      if (!(l_max > 0.0) || l_min > o.max_eigen_ratio * l_max) continue;
      const Eigen::Vector2d normal = eig.eigenvectors().col(0);  // (x: col, y: row)
      bool assessable = false, doubled = false;
      for (const double s : {1.0, -1.0}) {
        const SideResult side =
            ProbeSide(built, truth, near_truth, row, col, s * normal.x(), s * normal.y(), o);
        assessable = assessable || side.assessable;
        doubled = doubled || (side.assessable && side.doubled);
      }
      if (!assessable) continue;
      ++m.wall_cells_assessed;
      if (doubled) ++m.doubled_wall_cells;
    }
  }
  m.doubled_wall_frac = m.wall_cells_assessed > 0
                            ? static_cast<double>(m.doubled_wall_cells) / m.wall_cells_assessed
                            : kNaN;
  return m;
}

}  // namespace salsa::harness
