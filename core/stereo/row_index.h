// RowIndex: right-image keypoints bucketed by image row, for epipolar candidate search.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace salsa::stereo {

// Keypoints are bucketed by floor(y / bucket_px) and sorted by x inside a
// bucket, so a query touches only the rows within its tolerance and, by binary
// search, only the x range it asks for.
class RowIndex {
 public:
  explicit RowIndex(const std::vector<cv::KeyPoint>& keypoints, double bucket_px = 1.0);

  // Appends to `out` the index of every keypoint with |y - v| <= row_tol_px and
  // u_min <= x <= u_max. Clears `out` first.
  void Query(double v_px, double row_tol_px, double u_min_px, double u_max_px,
             std::vector<int>* out) const;

  size_t size() const { return index_.size(); }

 private:
  double bucket_px_;
  int first_bucket_ = 0;
  std::vector<int> offsets_;  // bucket b spans [offsets_[b], offsets_[b + 1]) of the arrays below
  std::vector<float> x_;      // sorted by (bucket, x)
  std::vector<float> y_;
  std::vector<int> index_;  // into the constructor's keypoints
};

}  // namespace salsa::stereo
