// Keypoint clusters (paper §2.1, Fig. 2a): SIFT keypoints linked by image distance.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace salsa::saliency {

// Groups of keypoint indices: the connected components of the graph that links two
// keypoints closer than link_px (single linkage), keeping groups with at least
// min_keypoints members. Union-find over a grid of link_px cells: each keypoint is
// compared with those in its 3×3 cells only. Groups are in order of their lowest index.
// core_neighbours > 1 (a choice beyond the paper, DBSCAN's rule): only keypoints with at
// least that many neighbours closer than link_px link; any other keypoint joins the
// group of its nearest such neighbour (or stays alone), so a sparse chain of corners
// (a table edge, a chair) cannot bridge two dense groups. <= 1: plain single linkage.
std::vector<std::vector<int>> ClusterKeypoints(const std::vector<cv::KeyPoint>& keypoints,
                                               double link_px, int min_keypoints,
                                               int core_neighbours = 1);

// CV_8U mask of the given size, 255 inside each cluster's convex hull grown by
// margin_px (Minkowski sum with a disc, polygonised with 16 vertices per hull vertex).
cv::Mat ClusterRegionMask(const std::vector<cv::KeyPoint>& keypoints,
                          const std::vector<std::vector<int>>& clusters, double margin_px,
                          cv::Size size);

}  // namespace salsa::saliency
