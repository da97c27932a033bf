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
  struct Entry {
    int bucket;
    float x;
    int index;
  };
  std::vector<Entry> entries;
  entries.reserve(keypoints.size());
  for (int i = 0; i < static_cast<int>(keypoints.size()); ++i) {
    const cv::Point2f& p = keypoints[i].pt;
    entries.push_back({static_cast<int>(std::floor(p.y / bucket_px_)), p.x, i});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.bucket != b.bucket ? a.bucket < b.bucket : a.x < b.x;
  });
  first_bucket_ = entries.front().bucket;
  offsets_.assign(static_cast<size_t>(entries.back().bucket - first_bucket_) + 2, 0);
  x_.reserve(entries.size());
  y_.reserve(entries.size());
  index_.reserve(entries.size());
  for (const Entry& e : entries) {
    ++offsets_[e.bucket - first_bucket_ + 1];
    x_.push_back(e.x);
    y_.push_back(keypoints[e.index].pt.y);
    index_.push_back(e.index);
  }
  std::partial_sum(offsets_.begin(), offsets_.end(), offsets_.begin());
}

void RowIndex::Query(double v, double row_tol, double u_min, double u_max,
                     std::vector<int>* out) const {
  out->clear();
  if (index_.empty()) return;
  const int num_buckets = static_cast<int>(offsets_.size()) - 1;
  const int b0 =
      std::max(0, static_cast<int>(std::floor((v - row_tol) / bucket_px_)) - first_bucket_);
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
