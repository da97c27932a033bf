// LandmarkDatabase: the bookkeeping kept per EKF landmark — its bounded set of SIFT
// descriptors, how often and when it was seen, and a free tag for the caller.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace salsa::slam {

struct Landmark {
  int id = -1;          // equals its index in EkfState (landmarks are never removed)
  cv::Mat descriptors;  // CV_32F rows, at most max_descriptors
  // Per descriptor row, world-frame (x, y) offset of its keypoint from the
  // observation's point in the sighting that stored the row: where the object's
  // keypoints lie around the point that stands for it. Empty when a sighting came
  // without row points (then no row has one).
  std::vector<Eigen::Vector2d> row_offsets_m;
  int anchor_rows = 0;        // leading rows from the first sighting, never evicted
  int next_evict = 0;         // next non-anchor row to overwrite once the set is full
  int times_observed = 0;     // sightings, the first one included
  int first_seen_frame = -1;  // Update call index
  int last_seen_frame = -1;
  double first_seen_travel_m = 0;  // odometry distance travelled at the first sighting
  double last_seen_travel_m = 0;   // ... at the latest sighting
  // Sum of the unit vectors of the world-frame lines of sight (pose heading +
  // bearing) of its sightings; zero when not known. Its direction is where the
  // landmark is seen from: a poster only from its front, so two landmarks a few
  // centimetres apart but seen from opposite sides of a wall are two objects.
  Eigen::Vector2d sight_sum = Eigen::Vector2d::Zero();
};

// Descriptor-set policy. A new landmark keeps the first sighting's rows (evenly
// subsampled to max_descriptors); the first anchor_rows of them are permanent, so the
// view from the first visit — the one a loop closure comes back to — is never lost.
// On re-observation, only the observation's rows that matched nothing (new views of
// the object) are added: appended while there is room, then overwriting the
// non-anchor rows oldest first.
class LandmarkDatabase {
 public:
  LandmarkDatabase(int max_descriptors, int anchor_descriptors);

  // Registers a landmark; its id is the next index. Returns the id. row_offsets_m:
  // one per descriptor row, or empty.
  int Add(const cv::Mat& descriptors, int frame, double travel_m,
          const std::vector<Eigen::Vector2d>& row_offsets_m = {});

  // A re-observation: updates counts and times, merges the unmatched rows (with
  // their offsets; a row stored without one drops the landmark's offsets).
  void RecordSighting(int id, const cv::Mat& observation_descriptors,
                      const std::vector<bool>& observation_row_matched, int frame, double travel_m,
                      const std::vector<Eigen::Vector2d>& row_offsets_m = {});

  int size() const { return static_cast<int>(landmarks_.size()); }
  const Landmark& operator[](int id) const { return landmarks_.at(id); }
  Landmark& operator[](int id) { return landmarks_.at(id); }
  const std::vector<Landmark>& all() const { return landmarks_; }

 private:
  void Insert(Landmark& lm, const cv::Mat& row, const Eigen::Vector2d* offset) const;

  int max_descriptors_;
  int anchor_descriptors_;
  std::vector<Landmark> landmarks_;
};

}  // namespace salsa::slam
