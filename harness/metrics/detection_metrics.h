// Salient-feature detection quality per frame, scored against the simulator's
// object-id image, and accumulated over a run.
//
// Per frame the inputs are image-size masks: each feature (or candidate) a
// CV_8U mask, non-zero on its pixels; and an object-id image, CV_32S, where a
// value >= 0 is the index of a feature object and a negative value is a wall,
// other geometry or nothing. Sizes must agree (asserted).
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace salsa::harness {

struct DetectionOptions {
  double min_overlap_frac =
      0.5;  // a feature is true when this share of its pixels is on one object, (0, 1]
  double min_area_px_vga =
      1500.0;  // visible object area for recall at 640x480, pixels, >= 0; scaled by W*H/(640*480)
  double min_inside_frac = 0.5;  // share of the object inside the image for recall, [0, 1]

  // nullopt when valid, else a message naming the field and its value.
  std::optional<std::string> Validate() const;
};

// min_area_px_vga * (W * H) / (640 * 480).
double ScaledMinArea(cv::Size image_size, double min_area_px_vga);

// The feature object under a mask: the object o >= 0 that covers the most of
// the mask's pixels, with overlap_frac = #(mask & id == o) / #(mask).
// true_positive = overlap_frac >= min_overlap_frac. object = -1 when the mask
// covers no object pixel (or is empty). Ties go to the lower object index.
struct FeatureMatch {
  int object = -1;
  double overlap_frac = 0.0;
  bool true_positive = false;
};

FeatureMatch MatchFeature(const cv::Mat& mask, const cv::Mat& object_ids, double min_overlap_frac);

// One frame's result.
struct FrameDetection {
  std::vector<FeatureMatch> features;  // one per feature mask, same order
  std::vector<int> eligible_objects;   // objects that count for recall, ascending
  std::vector<int> detected_objects;   // eligible objects with a true-positive feature, ascending
};

struct ObjectRecall {
  int frames_eligible = 0;  // frames where the object counted for recall
  int frames_detected = 0;  // of those, frames where it was detected
  double recall = 0.0;      // frames_detected / frames_eligible (NaN when 0)
};

// Accumulated over frames:
//   detection_precision = sum true-positive features / sum features
//   detection_recall    = sum detected eligible objects / sum eligible objects
//   features_per_frame  = sum features / frames
// An object is eligible in a frame when its visible pixel area (count of its
// id in the object-id image) >= ScaledMinArea and its inside fraction >=
// min_inside_frac. A true-positive feature on an ineligible object still
// counts for precision. Ratios are NaN when their denominator is 0.
// The candidate funnel: of all candidates, how many were kept (selected) and
// how many rejected candidates were true features by the same 50 % rule.
struct DetectionMetrics {
  double detection_precision = 0.0;
  double detection_recall = 0.0;
  double features_per_frame = 0.0;
  int frames = 0;
  int features = 0;
  int true_positive_features = 0;
  int objects_eligible = 0;  // summed over frames
  int objects_detected = 0;  // summed over frames
  std::map<int, ObjectRecall> per_object;
  int candidates = 0;
  int candidates_kept = 0;
  int candidates_rejected = 0;
  int rejected_true_features = 0;  // rejected candidates that were true features
  int kept_true_features = 0;      // kept candidates that were true features
};

class DetectionAccumulator {
 public:
  explicit DetectionAccumulator(const DetectionOptions& options = {});

  // Scores one frame's selected features. `inside_frac` gives, for every
  // object present in `object_ids`, the share of that object inside the image
  // (the simulator's projection); throws std::invalid_argument naming an
  // object that appears in the image but not in `inside_frac`.
  FrameDetection AddFrame(const std::vector<cv::Mat>& feature_masks, const cv::Mat& object_ids,
                          const std::map<int, double>& inside_frac);

  // Adds one frame's candidate funnel: every candidate mask and whether the
  // selection kept it (same length, asserted).
  void AddCandidates(const std::vector<cv::Mat>& candidate_masks, const std::vector<bool>& selected,
                     const cv::Mat& object_ids);

  // Adds another accumulator's sums (its Result(); the ratios are ignored):
  // one frame scored on its own, or a frame's sums kept in the front-end cache.
  void Add(const DetectionMetrics& sums);

  DetectionMetrics Result() const;
  const DetectionOptions& options() const { return options_; }

 private:
  DetectionOptions options_;
  DetectionMetrics sums_;
};

}  // namespace salsa::harness
