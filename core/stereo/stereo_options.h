// StereoOptions: matching, triangulation and uncertainty settings of StereoMeasurer.
#pragma once

#include <optional>
#include <string>

namespace salsa::stereo {

// SIFT settings for the right image (cv::SIFT::create's arguments). Use the
// detector's settings for the left image, so both sides find the same points.
struct SiftOptions {
  int max_features = 0;             // keep the N strongest keypoints; 0 keeps all
  int octave_layers = 3;            // layers per octave
  double contrast_threshold = 0.04; // DoG contrast threshold (image intensities in [0, 1])
  double edge_threshold = 10.0;     // principal-curvature ratio bound
  double sigma = 1.6;               // Gaussian sigma of octave 0, pixels

  std::optional<std::string> Validate() const;
};

// How the covariance of a feature's median point is modelled (see
// measurement_covariance.h).
enum class PointCovarianceModel {
  kSinglePoint,       // that of one triangulated point (errors shared by the keypoints)
  kMedianOfMatches,   // σ_d² × π / (2 n): the median of n independent disparities of
                      // points at one depth (u and v keep single-point noise)
};

// Where a feature's median is taken (see StereoMeasurer::Measure). For points at
// one depth the two agree exactly. With independent per-keypoint disparity
// errors, kCameraPoint takes X from one keypoint and Z from another, so the
// bearing picks up depth noise (≈ tan(bearing)·σ_Z/Z) that no pinhole model of
// one point has: in the seeded test, mean 2-D NEES ≈ 31 against ≈ 1 for
// kPixelDisparity. Hence kPixelDisparity is the default.
enum class MedianSpace {
  kCameraPoint,       // component-wise median of the triangulated (X, Y, Z) points
  kPixelDisparity,    // median u, median v, median d, then one triangulation
};

struct StereoOptions {
  // --- matching ---
  double max_row_diff_px = 1.5;      // |v_left - v_right| of a candidate, pixels
  double min_disparity_px = 1.0;     // smallest disparity u_left - u_right (> 0), pixels
  double max_disparity_px = 200.0;   // d_max, pixels
  double ratio_test = 0.8;           // best / second-best descriptor L2 distance below this
  bool accept_single_candidate = true;  // a lone candidate in the window needs no ratio test
  double max_descriptor_distance = 300.0;  // L2 bound on any match (OpenCV SIFT rows have norm ≈ 512)
  bool unique_right_matches = true;  // a right keypoint serves one left keypoint per feature (closest)
  int min_stereo_matches = 3;        // matches a feature needs to be measured
  bool diagnose_negative_disparity = true;  // a failing feature that matches at d <= 0 is kBehindCamera
  MedianSpace median_space = MedianSpace::kPixelDisparity;  // how the feature's point is formed

  // --- accepted ranges (robot frame, x-y plane) ---
  double min_range_m = 0.2;          // closer than this: kTooClose, metres
  double max_range_m = 10.0;         // farther than this: kTooFar, metres

  // --- uncertainty ---
  double disparity_sigma_px = 0.5;   // σ_d, standard deviation of a disparity, pixels
  double pixel_sigma_px = 0.5;       // standard deviation of u and of v, pixels
  PointCovarianceModel covariance_model = PointCovarianceModel::kSinglePoint;
  double spread_weight = 0.0;        // adds this × (π / 2n) × the matches' robust spread (0: off)
  double covariance_scale = 1.0;     // multiplies the (range, bearing) covariance, unitless
  double range_sigma_floor_m = 0.01;         // lower bound on σ_range, metres
  double bearing_sigma_floor_rad = 0.002;    // lower bound on σ_bearing, radians (≈ 0.11°)

  SiftOptions sift;                  // for ComputeRightFeatures

  // nullopt when valid, otherwise a message naming the first broken field.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::stereo
