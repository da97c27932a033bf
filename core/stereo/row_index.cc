#include "core/stereo/row_index.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace salsa::stereo {

RowIndex::RowIndex(const std::vector<cv::KeyPoint>& keypoints, double bucket_px)
    : bucket_px_(bucket_px) {
  assert(bucket_px > 0.0);
  if (keypoints.empty()) return;
  auto bucket_of = [&](float y) { return static_cast<int>(std::floor(y / bucket_px_)); };
  int lo = bucket_of(keypoints[0].pt.y), hi = lo;
  for (const cv::KeyPoint& k : keypoints) {
    lo = std::min(lo, bucket_of(k.pt.y));
    hi = std::max(hi, bucket_of(k.pt.y));
  }
  first_bucket_ = lo;
  std::vector<int> order(keypoints.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const int ba = bucket_of(keypoints[a].pt.y), bb = bucket_of(keypoints[b].pt.y);
    return ba != bb ? ba < bb : keypoints[a].pt.x < keypoints[b].pt.x;
  });
  offsets_.assign(static_cast<size_t>(hi - lo) + 2, 0);
  for (const cv::KeyPoint& k : keypoints) ++offsets_[bucket_of(k.pt.y) - lo + 1];
  std::partial_sum(offsets_.begin(), offsets_.end(), offsets_.begin());
  x_.reserve(order.size());
  y_.reserve(order.size());
  index_ = order;
  for (int i : order) {
    x_.push_back(keypoints[i].pt.x);
    y_.push_back(keypoints[i].pt.y);
  }
}

void RowIndex::Query(double v, double row_tol, double u_min, double u_max,
                     std::vector<int>* out) const {
  out->clear();
  if (index_.empty()) return;
  const int num_buckets = static_cast<int>(offsets_.size()) - 1;
  const int b0 = std::max(0, static_cast<int>(std::floor((v - row_tol) / bucket_px_)) - first_bucket_);
  const int b1 = std::min(num_buckets - 1,
                          static_cast<int>(std::floor((v + row_tol) / bucket_px_)) - first_bucket_);
  for (int b = b0; b <= b1; ++b) {
    const auto begin = x_.begin() + offsets_[b], end = x_.begin() + offsets_[b + 1];
    for (auto it = std::lower_bound(begin, end, static_cast<float>(u_min));
         it != end && *it <= u_max; ++it) {
      const size_t k = static_cast<size_t>(it - x_.begin());
      if (std::abs(y_[k] - v) <= row_tol) out->push_back(index_[k]);
    }
  }
}

}  // namespace salsa::stereo
