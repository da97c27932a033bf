// The image point that stands for a feature's region (StereoOptions::feature_point).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/stereo/feature_keypoints.h"
#include "core/stereo/stereo_rig.h"

namespace salsa::stereo {

// Mean (u, v) of the region's mask pixels (pixel centres at integers, as OpenCV
// keypoints); the bbox centre when the mask is empty; nullopt without a region
// or with no set pixel. Not invariant to a turn of the camera: a rotation maps
// the image by a homography, which moves the pixel centroid against the
// object's centre (on the three-room loop by up to 3 deg as a poster sweeps
// across the image during a turn in place).
std::optional<Eigen::Vector2d> RegionPixelCentroid(const FeatureKeypoints& f);

// The pixel of the region's mean viewing direction: the mean of the unit rays
// r̂ = (x, y, 1)/|(x, y, 1)| (x = (u - cx)/fx, y = (v - cy)/fy) of its pixels,
// each weighted by the solid angle it subtends (∝ 1/|(x, y, 1)|³), projected
// back to (u, v). Any rotation of the camera about its centre rotates this
// direction with the object, so it does not move against it when the robot
// turns in place. nullopt as RegionPixelCentroid.
std::optional<Eigen::Vector2d> RegionRayCentroid(const FeatureKeypoints& f, const StereoRig& rig);

// d(u, v) = a + b·u + c·v: the disparity of a plane in the left image (1/Z of a
// plane is affine in (u, v)).
struct DisparityPlane {
  double a = 0.0, b = 0.0, c = 0.0;
  int inliers = 0;      // matches within the final residual bound
  double rms_px = 0.0;  // RMS residual of the inliers, pixels
  // Standard error of c (pixels of disparity per image row) from the inliers'
  // residuals and spread in (u, v): how well the fit knows the plane's slope
  // along the image's vertical.
  double c_sigma = 0.0;

  double At(double u, double v) const { return a + b * u + c * v; }
};

// Least-squares plane through the (u, v, d) of the matches, refitted twice on
// the matches whose residual is within max(min_bound_px, 3 × 1.4826 × MAD).
// nullopt with fewer than min_inliers points (before or after rejection), or
// when the points are close to one line in the image (the fit's normal matrix
// has a reciprocal condition number below 1e-6 after centring and scaling).
std::optional<DisparityPlane> FitDisparityPlane(const std::vector<Eigen::Vector3d>& uvds,
                                                int min_inliers, double min_bound_px = 0.5);

// The unit normal, in the left camera frame, of the 3-D plane whose disparity
// is `plane`, pointing towards the camera. A plane n·X = ρ has disparity
// d = (fx·B/ρ)(n_x·x + n_y·y + n_z) at x = (u - cx)/fx, y = (v - cy)/fy, so
// n ∝ (b·fx, c·fy, a + b·cx + c·cy). nullopt for a zero plane.
std::optional<Eigen::Vector3d> DisparityPlaneNormal(const DisparityPlane& plane,
                                                    const StereoRig& rig);

// The area centroid, in the left camera frame, of the region laid on `plane`:
// each mask pixel back-projected at the plane's disparity, weighted by the area
// it covers there (∝ Z³ on a plane). For a flat object seen whole this is its
// centre from any viewpoint. nullopt without a region, or when the plane's
// disparity falls below min_disparity_px anywhere in the region.
std::optional<Eigen::Vector3d> RegionPlaneCentroid(const FeatureKeypoints& f, const StereoRig& rig,
                                                   const DisparityPlane& plane,
                                                   double min_disparity_px);

}  // namespace salsa::stereo
