#include "core/saliency/keypoint_clusters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <random>

namespace salsa::saliency {
namespace {

std::vector<cv::KeyPoint> At(const std::vector<cv::Point2f>& pts) {
  std::vector<cv::KeyPoint> k;
  for (const auto& p : pts) k.emplace_back(p, 3.0f);
  return k;
}

TEST(ClusterKeypoints, LinksAChainOfCloseKeypointsAndDropsSmallGroups) {
  // A chain of 6 points 10 px apart (linked at 12 px), and a far pair.
  std::vector<cv::Point2f> pts;
  for (int i = 0; i < 6; ++i) pts.push_back({100.0f + 10 * i, 50.0f});
  pts.push_back({400, 400});
  pts.push_back({405, 400});
  const auto clusters = ClusterKeypoints(At(pts), 12.0, 3);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0], (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(ClusterKeypoints(At(pts), 9.0, 3).size(), 0u);  // 10 px gaps no longer linked
  EXPECT_EQ(ClusterKeypoints(At(pts), 12.0, 2).size(), 2u);
}

// Two dense 5×5 grids (4 px pitch) joined by a sparse chain of corners 10 px apart:
// single linkage at 12 px makes one cluster; with core points (>= 4 neighbours) the
// sparse middle of the chain does not link, so the grids stay two clusters; the chain
// keypoints next to a grid join it.
TEST(ClusterKeypoints, CorePointsStopASparseChainBridgingTwoDenseGroups) {
  std::vector<cv::Point2f> pts;
  for (float ox : {100.0f, 216.0f}) {
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) pts.push_back({ox + 4 * i, 100.0f + 4 * j});
  }
  const int first_chain = static_cast<int>(pts.size());
  for (float x = 126.0f; x < 216.0f; x += 10.0f) pts.push_back({x, 108.0f});
  const auto k = At(pts);
  EXPECT_EQ(ClusterKeypoints(k, 12.0, 6).size(), 1u);
  EXPECT_EQ(ClusterKeypoints(k, 12.0, 6, 1).size(), 1u);  // 1 = single linkage
  const auto clusters = ClusterKeypoints(k, 12.0, 6, 4);
  ASSERT_EQ(clusters.size(), 2u);
  for (const auto& c : clusters) {
    EXPECT_GE(c.size(), 25u);
    EXPECT_LE(c.size(), 28u);  // a grid and the chain keypoints next to it
  }
  // The chain keypoint 10 px from the first grid's edge joined that grid.
  EXPECT_NE(std::find(clusters[0].begin(), clusters[0].end(), first_chain), clusters[0].end());
}

// Reference: single linkage over all pairs.
std::vector<int> AllPairsGroupSizes(const std::vector<cv::KeyPoint>& k, double link) {
  std::vector<int> parent(k.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  for (size_t i = 0; i < k.size(); ++i)
    for (size_t j = i + 1; j < k.size(); ++j)
      if (cv::norm(k[i].pt - k[j].pt) < link)
        parent[find(static_cast<int>(i))] = find(static_cast<int>(j));
  std::map<int, int> size;
  for (size_t i = 0; i < k.size(); ++i) ++size[find(static_cast<int>(i))];
  std::vector<int> sizes;
  for (auto& [root, n] : size) sizes.push_back(n);
  std::sort(sizes.begin(), sizes.end());
  return sizes;
}

TEST(ClusterKeypoints, GridEqualsAllPairsSingleLinkage) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> x(0, 640), y(0, 480);
  std::vector<cv::Point2f> pts(600);
  for (auto& p : pts) p = {x(rng), y(rng)};
  const auto k = At(pts);
  const auto clusters = ClusterKeypoints(k, 25.6, 1);
  std::vector<int> sizes;
  size_t total = 0;
  for (const auto& c : clusters) {
    sizes.push_back(static_cast<int>(c.size()));
    total += c.size();
  }
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(total, pts.size());
  EXPECT_EQ(sizes, AllPairsGroupSizes(k, 25.6));
}

TEST(ClusterRegionMask, CoversTheHullGrownByTheMargin) {
  const auto k = At({{100, 100}, {140, 100}, {140, 130}, {100, 130}, {120, 115}, {110, 105}});
  const std::vector<std::vector<int>> one = {{0, 1, 2, 3, 4, 5}};
  const cv::Mat bare = ClusterRegionMask(k, one, 0.0, {200, 200});
  const cv::Mat grown = ClusterRegionMask(k, one, 8.0, {200, 200});
  EXPECT_EQ(bare.at<uchar>(115, 120), 255);
  EXPECT_EQ(bare.at<uchar>(115, 146), 0);
  EXPECT_EQ(grown.at<uchar>(115, 146), 255);  // 6 px outside the right edge
  EXPECT_EQ(grown.at<uchar>(115, 150), 0);    // 10 px outside
  EXPECT_NEAR(cv::countNonZero(bare), 41 * 31, 80);
}

}  // namespace
}  // namespace salsa::saliency
