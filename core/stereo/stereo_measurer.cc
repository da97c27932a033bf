#include "core/stereo/stereo_measurer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

#include "core/geometry/angles.h"
#include "core/median.h"
#include "core/stereo/epipolar_matcher.h"
#include "core/stereo/measurement_covariance.h"
#include "core/stereo/range_bearing.h"
#include "core/stereo/region_point.h"
#include "core/stereo/row_index.h"
#include "core/stereo/triangulation.h"

namespace salsa::stereo {
namespace {

using core::Median;

// Component-wise median of the points and 1.4826 × the median absolute deviation.
void MedianAndSpread(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d* median,
                     Eigen::Vector3d* spread) {
  std::vector<double> c(points.size());
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < points.size(); ++i) c[i] = points[i][k];
    const double m = Median(c);
    for (size_t i = 0; i < points.size(); ++i) c[i] = std::abs(points[i][k] - m);
    (*median)[k] = m;
    (*spread)[k] = 1.4826 * Median(c);
  }
}

// True when the feature has a region that comes within margin_px of the border.
bool AtImageBorder(const FeatureKeypoints& f, int margin_px) {
  if (margin_px < 0 || f.bbox.empty() || f.image_size.empty()) return false;
  return f.bbox.x <= margin_px || f.bbox.y <= margin_px ||
         f.bbox.x + f.bbox.width >= f.image_size.width - margin_px ||
         f.bbox.y + f.bbox.height >= f.image_size.height - margin_px;
}

void CheckDescriptors(const std::vector<cv::KeyPoint>& keypoints, const cv::Mat& descriptors) {
  (void)keypoints;
  (void)descriptors;
  assert(keypoints.empty() ||
         (descriptors.type() == CV_32F && descriptors.rows == static_cast<int>(keypoints.size())));
}

}  // namespace

StereoMeasurer::StereoMeasurer(const StereoRig& rig, const StereoOptions& options)
    : rig_(rig), options_(options) {
  assert(!rig.Validate());
  assert(!options.Validate());
}

bool StereoMeasurer::IsUpright(const DisparityPlane& fitted) const {
  // The benefit of the doubt: the plane with its vertical slope c moved three
  // standard errors towards 0 (an upright surface's, with a level camera), so a
  // few noisy disparities on a small or far patch do not reject it.
  DisparityPlane plane = fitted;
  const double c_abs = std::max(0.0, std::abs(fitted.c) - 3.0 * fitted.c_sigma);
  plane.c = fitted.c < 0.0 ? -c_abs : c_abs;
  plane.a = fitted.a + (fitted.c - plane.c) * rig_.cy;  // the same disparity at the centre row
  const std::optional<Eigen::Vector3d> n_camera = DisparityPlaneNormal(plane, rig_);
  if (!n_camera) return true;  // nothing to test
  const Eigen::Vector3d n_robot = rig_.T_robot_left_camera.linear() * *n_camera;
  // The surface's tilt from vertical is its normal's elevation from horizontal.
  const double tilt_rad = std::asin(std::min(1.0, std::abs(n_robot.z())));
  return tilt_rad <= geometry::DegToRad(options_.max_surface_tilt_deg);
}

StereoResult StereoMeasurer::Measure(const std::vector<FeatureKeypoints>& features,
                                     const std::vector<cv::KeyPoint>& right_keypoints,
                                     const cv::Mat& right_descriptors) const {
  CheckDescriptors(right_keypoints, right_descriptors);
  const RowIndex index(right_keypoints);
  const RightView right{right_keypoints, right_descriptors, index};
  const DisparityWindow positive{options_.min_disparity_px, options_.max_disparity_px};
  const DisparityWindow negative{-options_.max_disparity_px, 0.0};

  StereoResult result;
  result.num_right_keypoints = static_cast<int>(right_keypoints.size());
  result.features.reserve(features.size());
  for (const FeatureKeypoints& feature : features) {
    CheckDescriptors(feature.keypoints, feature.descriptors);
    assert(feature.keypoints.empty() || right_keypoints.empty() ||
           feature.descriptors.cols == right_descriptors.cols);
    FeatureMeasurement& m = result.features.emplace_back();
    m.feature_index = feature.feature_index;
    m.num_keypoints = static_cast<int>(feature.keypoints.size());
    if (AtImageBorder(feature, options_.border_margin_px)) {
      m.status = StereoStatus::kAtImageBorder;
      continue;
    }

    const std::vector<StereoMatch> matches = MatchAlongRows(
        feature.keypoints, feature.descriptors, right, options_, positive, &m.num_with_candidates);
    m.num_matches = static_cast<int>(matches.size());
    if (m.num_matches < options_.min_stereo_matches) {
      m.status = StereoStatus::kTooFewMatches;
      if (options_.diagnose_negative_disparity) {
        m.num_negative_disparity_matches =
            static_cast<int>(MatchAlongRows(feature.keypoints, feature.descriptors, right, options_,
                                            negative, nullptr)
                                 .size());
        if (m.num_negative_disparity_matches >= options_.min_stereo_matches)
          m.status = StereoStatus::kBehindCamera;
      }
      continue;
    }

    std::vector<Eigen::Vector3d> uvds, points;
    uvds.reserve(matches.size());
    points.reserve(matches.size());
    for (const StereoMatch& match : matches) {
      const cv::Point2f& pl = feature.keypoints[match.left].pt;
      uvds.emplace_back(pl.x, pl.y, match.disparity_px);
      points.push_back(TriangulatePixel(rig_, uvds.back()));
    }
    Eigen::Vector3d p_camera, spread;
    MedianAndSpread(points, &p_camera, &spread);
    const bool test_upright = options_.max_surface_tilt_deg < 90.0;
    const bool test_planar = options_.max_plane_rms_px > 0.0;
    std::optional<DisparityPlane> plane;
    if (test_upright || test_planar || options_.feature_point == FeaturePoint::kRegionPlaneCentroid)
      plane = FitDisparityPlane(uvds, options_.plane_min_matches);
    if (test_upright && plane && !IsUpright(*plane)) {
      m.status = StereoStatus::kNotUpright;
      continue;
    }
    if (test_planar && plane && plane->rms_px > options_.max_plane_rms_px) {
      m.status = StereoStatus::kNotPlanar;
      continue;
    }
    std::optional<Eigen::Vector2d> centroid;
    std::optional<Eigen::Vector3d> plane_point;
    switch (options_.feature_point) {
      case FeaturePoint::kMatchedKeypoints:
        break;
      case FeaturePoint::kRegionCentroid:
        centroid = RegionPixelCentroid(feature);
        break;
      case FeaturePoint::kRegionPlaneCentroid:
        if (plane)
          plane_point = RegionPlaneCentroid(feature, rig_, *plane, options_.min_disparity_px);
        // The ray centroid too: the point when no plane fits, and in any case the
        // (u, v) whose disagreement with the matches widens the covariance below.
        [[fallthrough]];
      case FeaturePoint::kRegionRayCentroid:
        centroid = RegionRayCentroid(feature, rig_);
        break;
    }
    double centroid_offset_px = 0.0;  // |u_centroid - u_median of the matches|
    if (centroid || options_.median_space == MedianSpace::kPixelDisparity) {
      Eigen::Vector3d uvd_median, unused;
      MedianAndSpread(uvds, &uvd_median, &unused);
      if (centroid) {
        centroid_offset_px = std::abs(centroid->x() - uvd_median.x());
        uvd_median.head<2>() = *centroid;
      }
      p_camera = TriangulatePixel(rig_, uvd_median);
    }
    if (plane_point) p_camera = *plane_point;
    const Eigen::Vector3d p_robot = rig_.T_robot_left_camera * p_camera;
    const Eigen::Vector2d rb = RangeBearingOfPoint(p_robot.head<2>());
    m.range_m = rb.x();
    if (rb.x() > options_.max_range_m) {
      m.status = StereoStatus::kTooFar;
      continue;
    }
    if (rb.x() < options_.min_range_m || rb.x() <= 0.0) {
      m.status = StereoStatus::kTooClose;
      continue;
    }

    Observation obs;
    obs.range_m = rb.x();
    obs.bearing_rad = rb.y();
    if (centroid) {
      StereoOptions region = options_;  // the centroid's (u, v) noise is the region's
      region.pixel_sigma_px =
          std::sqrt(options_.region_sigma_px * options_.region_sigma_px +
                    options_.centroid_offset_weight * centroid_offset_px * centroid_offset_px);
      obs.covariance = RangeBearingCovariance(rig_, region, p_camera, m.num_matches, spread);
    } else {
      obs.covariance = RangeBearingCovariance(rig_, options_, p_camera, m.num_matches, spread);
    }
    obs.point_camera_m = p_camera;
    obs.feature_index = feature.feature_index;
    obs.descriptors.create(m.num_matches, feature.descriptors.cols, CV_32F);
    obs.row_points_robot_m.reserve(m.num_matches);
    for (int i = 0; i < m.num_matches; ++i) {
      feature.descriptors.row(matches[i].left).copyTo(obs.descriptors.row(i));
      obs.row_points_robot_m.push_back((rig_.T_robot_left_camera * points[i]).head<2>());
    }
    m.status = StereoStatus::kOk;
    m.observation = std::move(obs);
  }
  return result;
}

}  // namespace salsa::stereo
