// StereoOptions: matching, triangulation and uncertainty settings of StereoMeasurer.
#pragma once

#include <optional>
#include <string>

namespace salsa::stereo {

// How the covariance of a feature's median point is modelled (see
// measurement_covariance.h).
enum class PointCovarianceModel {
  kSinglePoint,      // that of one triangulated point (errors shared by the keypoints)
  kMedianOfMatches,  // σ_d² × π / (2 n): the median of n independent disparities of
                     // points at one depth (u and v keep single-point noise)
};

// Where a feature's median is taken (see StereoMeasurer::Measure). For points at
// one depth the two agree exactly. With independent per-keypoint disparity
// errors, kCameraPoint takes X from one keypoint and Z from another, so the
// bearing picks up depth noise (≈ tan(bearing)·σ_Z/Z) that no pinhole model of
// one point has: in the seeded test, mean 2-D NEES ≈ 31 against ≈ 1 for
// kPixelDisparity. Hence kPixelDisparity is the default.
enum class MedianSpace {
  kCameraPoint,     // component-wise median of the triangulated (X, Y, Z) points
  kPixelDisparity,  // median u, median v, median d, then one triangulation
};

// Which image point stands for the feature (see StereoMeasurer::Measure). The
// median of the matched keypoints is not the object's centre: it follows the
// texture (where SIFT finds points) and changes with which keypoints match from
// each view, so re-observations of one object disagree by several degrees of
// bearing. The centroid of the feature's region is a steadier estimate of the
// object's centre; its depth still comes from the matches (median disparity).
//
// A turn of the camera maps the image by a homography, so the region's pixel
// centroid moves against the object as it sweeps across the image (on the
// three-room loop, a poster's bearing error went from -0.8 to -3.0 deg during one
// turn in place); its mean viewing direction does not (-1.9 to -1.8 deg there).
// An object seen obliquely still fills more solid angle on its near side; laying
// the region on the plane fitted to the matches' disparities and taking its area
// centroid removes that as well, for flat objects (region_point.h), hence the
// default kRegionPlaneCentroid (what each choice gave: docs/TUNING.md).
enum class FeaturePoint {
  kMatchedKeypoints,  // median (u, v) of the stereo-matched keypoints (see MedianSpace)
  kRegionCentroid,    // pixel centroid (u, v) of the region's mask, median disparity of the matches
  kRegionRayCentroid,    // the region's mean viewing direction, median disparity of the matches
  kRegionPlaneCentroid,  // area centroid of the region on the matches' disparity plane; the ray
                         // centroid when no plane fits (fewer than plane_min_matches inliers)
};

struct StereoOptions {
  // --- matching ---
  double max_row_diff_px = 1.5;         // |v_left - v_right| of a candidate, pixels
  double min_disparity_px = 1.0;        // smallest disparity u_left - u_right (> 0), pixels
  double max_disparity_px = 200.0;      // d_max, pixels
  double ratio_test = 0.8;              // best / second-best descriptor L2 distance below this
  bool accept_single_candidate = true;  // a lone candidate in the window needs no ratio test
  double max_descriptor_distance =
      300.0;  // L2 bound on any match (OpenCV SIFT rows have norm ≈ 512)
  bool unique_right_matches =
      true;                    // a right keypoint serves one left keypoint per feature (closest)
  int min_stereo_matches = 3;  // matches a feature needs to be measured
  bool diagnose_negative_disparity =
      true;  // a failing feature that matches at d <= 0 is kBehindCamera
  MedianSpace median_space = MedianSpace::kPixelDisparity;  // how the feature's point is formed
  FeaturePoint feature_point =
      FeaturePoint::kRegionPlaneCentroid;  // the image point of a feature (with a region)
  int plane_min_matches = 8;  // kRegionPlaneCentroid: inlier matches a disparity plane needs, >= 3
  // A feature whose region comes within this many pixels of the image border is
  // rejected (kAtImageBorder): the object is probably cut off, so its region's
  // centroid (and the matched keypoints) are not its centre; a region cut by the
  // border moves its centroid as the view turns. -1 disables the test. 3 (a
  // region touching the border, give or take the contour's pixels): on the train
  // apartments 20 rejected four in ten true features, and 3 gave a better final
  // pose, ATE and landmark RMSE (docs/TUNING.md).
  int border_margin_px = 3;
  // A feature whose matches fit a disparity plane (plane_min_matches inliers)
  // tilted more than this from vertical, in the robot frame, is rejected
  // (kNotUpright): a patterned floor, a table top or a rug seen at a grazing
  // angle is no salient object (the truth's false features on the train
  // apartments were mostly floor tiles), and the region on it moves with the
  // view. Degrees in [0, 90]; 90: off. A feature with no plane is not tested.
  // 45 (60 gave the same): one false landmark fewer per train apartment
  // (docs/TUNING.md).
  double max_surface_tilt_deg = 45.0;
  // A feature whose disparity plane fits its matches with an RMS residual above
  // this (pixels) is rejected (kNotPlanar): its keypoints lie at several depths
  // (a plant, a region spanning an object and the wall behind it), so no one
  // point stands for it. 0: off. A feature with no plane is not tested.
  // 0.5 went with the detector's textured outlines (docs/TUNING.md).
  double max_plane_rms_px = 0.0;

  // --- accepted ranges (robot frame, x-y plane) ---
  double min_range_m = 0.2;   // closer than this: kTooClose, metres
  double max_range_m = 10.0;  // farther than this: kTooFar, metres

  // --- uncertainty ---
  double disparity_sigma_px = 0.5;  // σ_d, standard deviation of a disparity, pixels
  double pixel_sigma_px = 0.5;      // standard deviation of u and of v, pixels
  // Standard deviation of u and of v of a region centroid (kRegion*Centroid),
  // pixels, in place of pixel_sigma_px. The detector's region boundary moves from
  // view to view; on the three-room loop the centroid's bearing scatters by about
  // 0.9 deg (sd, straight driving) = 6.5 px at fx = 416.
  double region_sigma_px = 6.0;
  // The region centroid and the median of the matched keypoints both estimate the
  // object's centre; where they disagree by Δu pixels, this × Δu² is added to the
  // centroid's u and v variance (a region that took in background, or lost part
  // of the object, shows as a disagreement). 0: off.
  double centroid_offset_weight = 1.0;
  PointCovarianceModel covariance_model = PointCovarianceModel::kSinglePoint;
  double spread_weight = 0.0;     // adds this × (π / 2n) × the matches' robust spread (0: off)
  double covariance_scale = 1.0;  // multiplies the (range, bearing) covariance, unitless
  double range_sigma_floor_m = 0.01;       // lower bound on σ_range, metres
  double bearing_sigma_floor_rad = 0.002;  // lower bound on σ_bearing, radians (≈ 0.11°)

  // nullopt when valid, otherwise a message naming the first broken field.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::stereo
