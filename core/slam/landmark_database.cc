#include "core/slam/landmark_database.h"

#include <algorithm>
#include <cassert>

namespace salsa::slam {

LandmarkDatabase::LandmarkDatabase(int max_descriptors, int anchor_descriptors)
    : max_descriptors_(max_descriptors), anchor_descriptors_(anchor_descriptors) {
  assert(max_descriptors_ >= 1 && anchor_descriptors_ >= 0 &&
         anchor_descriptors_ <= max_descriptors_);
}

int LandmarkDatabase::Add(const cv::Mat& descriptors, int frame, double travel_m,
                          const std::vector<Eigen::Vector2d>& row_offsets_m) {
  Landmark lm;
  lm.id = size();
  const int rows = descriptors.rows;
  const bool offsets = !row_offsets_m.empty();
  assert(!offsets || static_cast<int>(row_offsets_m.size()) == rows);
  if (rows <= max_descriptors_) {
    lm.descriptors = descriptors.clone();
    lm.row_offsets_m = row_offsets_m;
  } else {
    lm.descriptors.create(max_descriptors_, descriptors.cols, descriptors.type());
    for (int i = 0; i < max_descriptors_; ++i) {
      const int r = static_cast<int>(static_cast<long>(i) * rows / max_descriptors_);
      descriptors.row(r).copyTo(lm.descriptors.row(i));
      if (offsets) lm.row_offsets_m.push_back(row_offsets_m[r]);
    }
  }
  lm.anchor_rows = std::min(lm.descriptors.rows, anchor_descriptors_);
  lm.next_evict = lm.anchor_rows;
  lm.times_observed = 1;
  lm.first_seen_frame = lm.last_seen_frame = frame;
  lm.first_seen_travel_m = lm.last_seen_travel_m = travel_m;
  landmarks_.push_back(std::move(lm));
  return landmarks_.back().id;
}

void LandmarkDatabase::Insert(Landmark& lm, const cv::Mat& row,
                              const Eigen::Vector2d* offset) const {
  if (lm.descriptors.rows >= max_descriptors_ && lm.anchor_rows >= max_descriptors_)
    return;  // all rows are permanent: nothing is stored
  // Offsets are kept only while every row has one.
  if (!offset || (lm.row_offsets_m.size() != static_cast<size_t>(lm.descriptors.rows)))
    lm.row_offsets_m.clear();
  const bool keep = offset && (lm.descriptors.empty() || !lm.row_offsets_m.empty());
  if (lm.descriptors.empty()) {
    lm.descriptors = row.clone();
    if (keep) lm.row_offsets_m.push_back(*offset);
    return;
  }
  if (lm.descriptors.rows < max_descriptors_) {
    lm.descriptors.push_back(row);
    if (keep) lm.row_offsets_m.push_back(*offset);
    return;
  }
  row.copyTo(lm.descriptors.row(lm.next_evict));
  if (keep) lm.row_offsets_m[lm.next_evict] = *offset;
  lm.next_evict = lm.next_evict + 1 < max_descriptors_ ? lm.next_evict + 1 : lm.anchor_rows;
}

void LandmarkDatabase::RecordSighting(int id, const cv::Mat& observation_descriptors,
                                      const std::vector<bool>& observation_row_matched, int frame,
                                      double travel_m,
                                      const std::vector<Eigen::Vector2d>& row_offsets_m) {
  Landmark& lm = landmarks_.at(id);
  const bool offsets = !row_offsets_m.empty();
  assert(!offsets || static_cast<int>(row_offsets_m.size()) == observation_descriptors.rows);
  ++lm.times_observed;
  lm.last_seen_frame = frame;
  lm.last_seen_travel_m = travel_m;
  for (int r = 0; r < observation_descriptors.rows; ++r) {
    const bool matched =
        r < static_cast<int>(observation_row_matched.size()) && observation_row_matched[r];
    if (!matched) Insert(lm, observation_descriptors.row(r), offsets ? &row_offsets_m[r] : nullptr);
  }
}

}  // namespace salsa::slam
