// StereoMeasurer: turns selected features into range-bearing observations with a
// rectified stereo pair (PAPER_NOTES.md, "Stereo measurement").
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/stereo/feature_keypoints.h"
#include "core/stereo/region_point.h"
#include "core/stereo/right_features.h"
#include "core/stereo/stereo_options.h"
#include "core/stereo/stereo_result.h"
#include "core/stereo/stereo_rig.h"

namespace salsa::stereo {

class StereoMeasurer {
 public:
  // Asserts that the rig and options are valid.
  StereoMeasurer(const StereoRig& rig, const StereoOptions& options);

  // For each feature, each left keypoint (u, v) is matched to the right
  // keypoints with |v - v_r| <= max_row_diff_px and min_disparity_px <= d =
  // u - u_r <= max_disparity_px (a row-bucketed search): the best two by L2
  // descriptor distance, the ratio test, max_descriptor_distance, and per
  // feature a right keypoint used once. The feature's point is the
  // triangulation (triangulation.h) of the median (u, v, d) of its matches
  // (kPixelDisparity, default) or the component-wise median of the triangulated
  // matches (kCameraPoint); see MedianSpace. With a region, FeaturePoint
  // kRegionPlaneCentroid (default) takes the region's area centroid on the
  // disparity plane of the matches (region_point.h), or, when no plane fits,
  // what kRegionRayCentroid takes: (u, v) from the region's mean viewing
  // direction and d the median disparity of the matches; kRegionCentroid takes
  // (u, v) from the region's pixel centroid. A feature whose region is within
  // border_margin_px of the image border is kAtImageBorder before any matching.
  // Range, bearing and covariance follow
  // in the robot frame (measurement_covariance.h). Observation::descriptors are
  // the matched left rows, in keypoint order, and row_points_robot_m their
  // triangulated points. Every input feature gets a
  // FeatureMeasurement with a status, in input order: too few matches gives
  // kTooFewMatches (or kBehindCamera, see StereoStatus); else kTooFar, kTooClose
  // or kOk by the planar range. With max_surface_tilt_deg < 90, a feature whose
  // matches fit a disparity plane tilted more than that from vertical is
  // kNotUpright before its point is formed; with max_plane_rms_px > 0, one whose
  // matches fit their plane worse than that is kNotPlanar.
  // Asserts descriptors are CV_32F with one row per keypoint and equal widths.
  StereoResult Measure(const std::vector<FeatureKeypoints>& features,
                       const std::vector<cv::KeyPoint>& right_keypoints,
                       const cv::Mat& right_descriptors) const;
  StereoResult Measure(const std::vector<FeatureKeypoints>& features,
                       const RightFeatures& right) const {
    return Measure(features, right.keypoints, right.descriptors);
  }

  const StereoRig& rig() const { return rig_; }
  const StereoOptions& options() const { return options_; }

 private:
  // The plane's surface is within max_surface_tilt_deg of vertical in the robot
  // frame, or cannot be told from it: its vertical slope less three standard errors.
  bool IsUpright(const DisparityPlane& plane) const;

  StereoRig rig_;
  StereoOptions options_;
};

}  // namespace salsa::stereo
