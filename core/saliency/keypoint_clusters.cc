#include "core/saliency/keypoint_clusters.h"

#include "core/saliency/union_find.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <unordered_map>

namespace salsa::saliency {
std::vector<std::vector<int>> ClusterKeypoints(const std::vector<cv::KeyPoint>& keypoints,
                                               double link_px, int min_keypoints,
                                               int core_neighbours) {
  assert(link_px > 0.0);
  const int n = static_cast<int>(keypoints.size());
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);

  // Grid cells of side link_px, keyed by (cx, cy).
  auto key = [](long long cx, long long cy) { return (cx << 32) ^ (cy & 0xffffffffLL); };
  std::unordered_map<long long, std::vector<int>> grid;
  grid.reserve(static_cast<size_t>(n));
  std::vector<std::pair<long long, long long>> cell(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    cell[i] = {static_cast<long long>(std::floor(keypoints[i].pt.x / link_px)),
               static_cast<long long>(std::floor(keypoints[i].pt.y / link_px))};
    grid[key(cell[i].first, cell[i].second)].push_back(i);
  }
  const double link2 = link_px * link_px;
  // Calls visit(j) for every keypoint j != i closer than link_px to i.
  auto for_neighbours = [&](int i, auto&& visit) {
    for (long long dy = -1; dy <= 1; ++dy) {
      for (long long dx = -1; dx <= 1; ++dx) {
        auto it = grid.find(key(cell[i].first + dx, cell[i].second + dy));
        if (it == grid.end()) continue;
        for (int j : it->second) {
          if (j == i) continue;
          const double ex = keypoints[j].pt.x - keypoints[i].pt.x;
          const double ey = keypoints[j].pt.y - keypoints[i].pt.y;
          if (ex * ex + ey * ey < link2) visit(j);
        }
      }
    }
  };
  // Core keypoints: at least core_neighbours neighbours (every keypoint when <= 1).
  std::vector<char> core(static_cast<size_t>(n), 1);
  if (core_neighbours > 1) {
    for (int i = 0; i < n; ++i) {
      int count = 0;
      for_neighbours(i, [&](int) { ++count; });
      core[i] = count >= core_neighbours;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!core[i]) continue;
    for_neighbours(i, [&](int j) {
      if (j < i || !core[j]) return;
      Union(parent, i, j);
    });
  }
  // A non-core keypoint joins the group of its nearest core neighbour, if any
  // (it does not link groups).
  if (core_neighbours > 1) {
    std::vector<int> attach(static_cast<size_t>(n), -1);
    for (int i = 0; i < n; ++i) {
      if (core[i]) continue;
      double best = link2;
      for_neighbours(i, [&](int j) {
        if (!core[j]) return;
        const double ex = keypoints[j].pt.x - keypoints[i].pt.x;
        const double ey = keypoints[j].pt.y - keypoints[i].pt.y;
        const double d2 = ex * ex + ey * ey;
        if (d2 < best) {
          best = d2;
          attach[i] = j;
        }
      });
    }
    for (int i = 0; i < n; ++i) {
      if (attach[i] >= 0) parent[i] = Find(parent, attach[i]);
    }
  }
  std::vector<int> group_of_root(static_cast<size_t>(n), -1);
  std::vector<std::vector<int>> groups;
  for (int i = 0; i < n; ++i) {
    const int r = Find(parent, i);
    if (group_of_root[r] < 0) {
      group_of_root[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of_root[r]].push_back(i);
  }
  std::vector<std::vector<int>> clusters;
  for (auto& g : groups) {
    if (static_cast<int>(g.size()) >= min_keypoints) clusters.push_back(std::move(g));
  }
  return clusters;
}

cv::Mat ClusterRegionMask(const std::vector<cv::KeyPoint>& keypoints,
                          const std::vector<std::vector<int>>& clusters, double margin_px,
                          cv::Size size) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  constexpr int kDiscVertices = 16;
  constexpr int kShift = 4;  // sub-pixel vertices for fillConvexPoly
  constexpr double kScale = 1 << kShift;
  for (const auto& cluster : clusters) {
    std::vector<cv::Point2f> pts;
    pts.reserve(cluster.size());
    for (int i : cluster) pts.push_back(keypoints[i].pt);
    std::vector<cv::Point2f> hull;
    cv::convexHull(pts, hull);
    std::vector<cv::Point2f> grown;
    if (margin_px > 0.0) {
      grown.reserve(hull.size() * kDiscVertices);
      for (const auto& p : hull) {
        for (int k = 0; k < kDiscVertices; ++k) {
          const double a = 2.0 * CV_PI * k / kDiscVertices;
          grown.emplace_back(static_cast<float>(p.x + margin_px * std::cos(a)),
                             static_cast<float>(p.y + margin_px * std::sin(a)));
        }
      }
      cv::convexHull(std::vector<cv::Point2f>(grown), grown);
    } else {
      grown = hull;
    }
    std::vector<cv::Point> poly;
    poly.reserve(grown.size());
    for (const auto& p : grown) {
      poly.emplace_back(static_cast<int>(std::lround(p.x * kScale)),
                        static_cast<int>(std::lround(p.y * kScale)));
    }
    cv::fillConvexPoly(mask, poly, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return mask;
}

}  // namespace salsa::saliency
