// Ratio-test matching between a landmark's stored SIFT descriptors and one
// observation's descriptors (brute-force L2).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace salsa::slam {

struct DescriptorMatch {
  int matches = 0;                            // distinct observation rows matched
  std::vector<bool> observation_row_matched;  // one flag per observation row
  std::vector<int>
      landmark_row;  // per observation row: the nearest landmark row matched to it, -1 none
};

// For every landmark row, finds its nearest and second-nearest observation rows; the
// nearest is a match when d1 < ratio * d2 (Lowe's test). The test runs inside the
// observation's rows because they are distinct keypoints of one frame, whereas the
// landmark's set holds repeated views of the same keypoints (which would make every
// true match fail the test). An observation row matched by several landmark rows
// counts once, paired with the nearest of them. An observation with fewer than two rows matches
// nothing (the ratio test is undefined). Both matrices: CV_32F, 128 columns (any equal width
// works); an empty matrix matches nothing.
DescriptorMatch MatchDescriptors(const cv::Mat& observation_descriptors,
                                 const cv::Mat& landmark_descriptors, double ratio);

}  // namespace salsa::slam
