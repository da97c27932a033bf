// StereoResult: what StereoMeasurer::Measure made of each feature, and why.
#pragma once

#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "core/stereo/observation.h"

namespace salsa::stereo {

enum class StereoStatus {
  kOk,             // measured; the observation is set
  kTooFewMatches,  // fewer than min_stereo_matches stereo matches
  kBehindCamera,   // too few matches, but at least min_stereo_matches at disparity <= 0:
                   // a point behind the camera (or a swapped left/right pair)
  kTooFar,         // median point's planar range > max_range_m
  kTooClose,       // median point's planar range < min_range_m
  kAtImageBorder,  // the feature's region is within border_margin_px of the image border
  kNotUpright,     // the matches' disparity plane is tilted more than max_surface_tilt_deg from
                   // vertical (a floor, a table top): not an object on a wall or an upright front
  kNotPlanar,      // the matches fit their disparity plane with an RMS residual above
                   // max_plane_rms_px: keypoints at several depths
};

std::string_view ToString(StereoStatus status);

struct FeatureMeasurement {
  int feature_index = -1;
  StereoStatus status = StereoStatus::kTooFewMatches;
  int num_keypoints = 0;        // left keypoints of the feature
  int num_with_candidates = 0;  // left keypoints with a right keypoint inside the search window
  int num_matches = 0;          // stereo matches kept (after ratio test and uniqueness)
  int num_negative_disparity_matches = 0;  // only counted when diagnosing a failing feature
  double range_m =
      std::numeric_limits<double>::quiet_NaN();  // when triangulated (kOk, kTooFar, kTooClose)
  std::optional<Observation> observation;        // set exactly when status == kOk
};

struct StereoResult {
  std::vector<FeatureMeasurement> features;  // one per input feature, in input order
  int num_right_keypoints = 0;

  int Count(StereoStatus status) const;
  int num_ok() const { return Count(StereoStatus::kOk); }
  // The observations of the kOk features, in input order.
  std::vector<Observation> Observations() const;
};

}  // namespace salsa::stereo
