// Loop-closure evidence: two camera images side by side with their matched
// SIFT keypoints joined, and a caption saying what was matched. Plus the
// deterministic descriptor matcher the caller uses to find those matches.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

namespace salsa::harness {

// Rows of `a` and `b` are descriptors (CV_32F, same number of columns;
// asserted). For each row i of a: its nearest row j of b by L2 distance
// (ties: the lowest j) is kept when d1 < ratio · d2, d2 the distance to the
// second-nearest row of b (Lowe's ratio test; with a single row in b there is
// no second and the match is kept). Then each row of b keeps at most one
// match: the a row nearest to it (ties: the lowest i). Returns (i, j) pairs
// in ascending i; empty when a or b is empty.
std::vector<std::pair<int, int>> MatchDescriptors(const cv::Mat& a, const cv::Mat& b,
                                                  double ratio = 0.8);

// The figure, CV_8UC3 BGR: first image at the left, second to its right (top
// aligned, grey or BGRA converted to BGR), a caption strip at the bottom.
// Width = first.cols + second.cols (at least kMinMatchFigureWidthPx when both
// are empty), height = max(rows) + kCaptionStripPx. Every keypoint is a small
// yellow circle; each match (first_kp index, second_kp index) a bright-green
// line between the two keypoints (2 px, 1 px when there are more than
// kThinLinesAboveMatches), with its end points ringed. Matches with an
// index out of range are skipped. The caption shrinks to fit the width.
inline constexpr int kCaptionStripPx = 32;
inline constexpr int kMinMatchFigureWidthPx = 320;
inline constexpr size_t kThinLinesAboveMatches = 20;
cv::Mat DrawMatchPair(const cv::Mat& first_bgr, const std::vector<cv::KeyPoint>& first_kp,
                      const cv::Mat& second_bgr, const std::vector<cv::KeyPoint>& second_kp,
                      const std::vector<std::pair<int, int>>& matches, const std::string& caption);

}  // namespace salsa::harness
