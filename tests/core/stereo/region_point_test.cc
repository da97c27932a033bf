#include "core/stereo/region_point.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/geometry/angles.h"
#include "core/stereo/triangulation.h"
#include "sim/random.h"

namespace salsa::stereo {
namespace {

// A flat rectangle in the world: centre, unit in-plane axes, half sizes.
struct Rectangle {
  Eigen::Vector3d centre, axis_u, axis_v;
  double half_u = 0.0, half_v = 0.0;
  Eigen::Vector3d Normal() const { return axis_u.cross(axis_v); }
};

StereoRig Rig640() {
  StereoRig rig;
  rig.fx = rig.fy = 415.7;
  rig.cx = 319.5;
  rig.cy = 239.5;
  return rig;
}

// A camera at the origin turned by yaw about its vertical (y) axis: R_camera_world.
Eigen::Matrix3d Yaw(double yaw_rad) {
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

// The rectangle's mask as the camera R_camera_world sees it (a ray per pixel
// centre), as a FeatureKeypoints region in a 640×480 image.
FeatureKeypoints Rasterise(const StereoRig& rig, const Eigen::Matrix3d& R_camera_world,
                           const Rectangle& rect) {
  cv::Mat full(480, 640, CV_8U, cv::Scalar(0));
  const Eigen::Vector3d n = R_camera_world * rect.Normal();
  const Eigen::Vector3d c = R_camera_world * rect.centre;
  const Eigen::Vector3d au = R_camera_world * rect.axis_u, av = R_camera_world * rect.axis_v;
  for (int v = 0; v < full.rows; ++v) {
    for (int u = 0; u < full.cols; ++u) {
      const Eigen::Vector3d ray((u - rig.cx) / rig.fx, (v - rig.cy) / rig.fy, 1.0);
      const double t = n.dot(c) / n.dot(ray);
      if (!(t > 0.0)) continue;
      const Eigen::Vector3d q = t * ray - c;
      if (std::abs(q.dot(au)) <= rect.half_u && std::abs(q.dot(av)) <= rect.half_v)
        full.at<uchar>(v, u) = 255;
    }
  }
  FeatureKeypoints f;
  f.bbox = cv::boundingRect(full);
  f.mask = full(f.bbox).clone();
  f.image_size = full.size();
  return f;
}

// World azimuth (about the camera's vertical axis) of the pixel (u, v) seen by R_camera_world.
double WorldAzimuth(const StereoRig& rig, const Eigen::Matrix3d& R_camera_world,
                    const Eigen::Vector2d& uv) {
  const Eigen::Vector3d ray_camera((uv.x() - rig.cx) / rig.fx, (uv.y() - rig.cy) / rig.fy, 1.0);
  const Eigen::Vector3d ray_world = R_camera_world.transpose() * ray_camera;
  return std::atan2(ray_world.x(), ray_world.z());
}

// A poster 0.8 m wide, 1.77 m away, seen 38° off its normal (the three-room
// loop's abstract print during the first turn).
Rectangle ObliquePoster() {
  const double off = geometry::DegToRad(38.0);
  Rectangle r;
  r.centre = Eigen::Vector3d(0.0, 0.0, 1.77);
  r.axis_u = Eigen::Vector3d(std::cos(off), 0.0, std::sin(off));  // tilted away on the right
  r.axis_v = Eigen::Vector3d::UnitY();
  r.half_u = 0.4;
  r.half_v = 0.4;
  return r;
}

// The camera turns in place by -24..+24 deg, sweeping the poster across the
// image: the pixel centroid's world direction moves by more than 1.5 deg, the
// mean viewing direction's by less than 0.1 deg (the mask's pixel quantisation).
TEST(RegionRayCentroid, DoesNotMoveAgainstTheObjectWhenTheCameraTurns) {
  const StereoRig rig = Rig640();
  const Rectangle poster = ObliquePoster();
  std::vector<double> pixel_az, ray_az;
  for (double yaw_deg = -24.0; yaw_deg <= 24.0; yaw_deg += 8.0) {
    const Eigen::Matrix3d R = Yaw(geometry::DegToRad(yaw_deg));
    const FeatureKeypoints f = Rasterise(rig, R, poster);
    ASSERT_GT(f.bbox.x, 0);
    ASSERT_LT(f.bbox.x + f.bbox.width, 640);
    pixel_az.push_back(WorldAzimuth(rig, R, *RegionPixelCentroid(f)));
    ray_az.push_back(WorldAzimuth(rig, R, *RegionRayCentroid(f, rig)));
  }
  auto span = [](const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  };
  EXPECT_GT(geometry::RadToDeg(span(pixel_az)), 1.5);  // measured 2.26
  EXPECT_LT(geometry::RadToDeg(span(ray_az)), 0.1);    // measured 0.07: the mask's pixel edges
}

TEST(RegionRayCentroid, IsThePixelCentroidForASmallCentredRegion) {
  const StereoRig rig = Rig640();
  FeatureKeypoints f;
  f.bbox = cv::Rect(310, 230, 20, 20);  // the mask-less region is the whole box
  const Eigen::Vector2d pixel = *RegionPixelCentroid(f);
  const Eigen::Vector2d ray = *RegionRayCentroid(f, rig);
  EXPECT_NEAR(pixel.x(), 319.5, 1e-12);
  EXPECT_NEAR(pixel.y(), 239.5, 1e-12);
  EXPECT_NEAR(ray.x(), 319.5, 1e-9);  // symmetric about the principal point
  EXPECT_NEAR(ray.y(), 239.5, 1e-9);
  EXPECT_FALSE(RegionRayCentroid(FeatureKeypoints{}, rig));
  f.mask = cv::Mat(20, 20, CV_8U, cv::Scalar(0));
  EXPECT_FALSE(RegionRayCentroid(f, rig));
  EXPECT_FALSE(RegionPixelCentroid(f));
}

// (u, v, d) of points on the poster, with disparity noise and a few outliers.
std::vector<Eigen::Vector3d> PosterMatches(const StereoRig& rig, const Rectangle& r, int n,
                                           double sigma_d, int outliers, std::uint64_t seed) {
  sim::GaussianStream rng(seed);
  std::vector<Eigen::Vector3d> uvds;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = r.centre + r.half_u * (2 * rng.Uniform01() - 1) * r.axis_u +
                              r.half_v * (2 * rng.Uniform01() - 1) * r.axis_v;
    Eigen::Vector3d uvd = ProjectToUvd(rig, p);
    uvd.z() += sigma_d * rng.Standard() + (i < outliers ? 8.0 : 0.0);
    uvds.push_back(uvd);
  }
  return uvds;
}

TEST(FitDisparityPlane, RecoversAPlaneDespiteOutliers) {
  const StereoRig rig = Rig640();
  const Rectangle poster = ObliquePoster();
  const std::vector<Eigen::Vector3d> uvds = PosterMatches(rig, poster, 40, 0.3, 4, 7);
  const auto plane = FitDisparityPlane(uvds, 8);
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->inliers, 36);  // the four 8-px outliers are out
  EXPECT_LT(plane->rms_px, 0.5);
  // The slope's standard error: 0.3 px noise over a spread of ~100 rows.
  EXPECT_GT(plane->c_sigma, 0.0005);
  EXPECT_LT(plane->c_sigma, 0.01);
  for (const Eigen::Vector3d& p :
       std::vector<Eigen::Vector3d>{poster.centre, poster.centre + 0.3 * poster.axis_u}) {
    const Eigen::Vector3d uvd = ProjectToUvd(rig, p);
    EXPECT_NEAR(plane->At(uvd.x(), uvd.y()), uvd.z(), 0.2);
  }
}

TEST(FitDisparityPlane, NeedsEnoughPointsOffOneLine) {
  const StereoRig rig = Rig640();
  EXPECT_FALSE(FitDisparityPlane(PosterMatches(rig, ObliquePoster(), 5, 0.1, 0, 3), 8));
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 20; ++i) line.emplace_back(100.0 + 5 * i, 200.0, 20.0 + 0.1 * i);
  EXPECT_FALSE(FitDisparityPlane(line, 8));
}

// The area centroid on the fitted plane is the poster's centre, seen obliquely,
// where the mean viewing direction is a degree or more off.
TEST(RegionPlaneCentroid, IsTheCentreOfAnObliqueFlatObject) {
  const StereoRig rig = Rig640();
  const Rectangle poster = ObliquePoster();
  const FeatureKeypoints f = Rasterise(rig, Eigen::Matrix3d::Identity(), poster);
  const auto plane = FitDisparityPlane(PosterMatches(rig, poster, 40, 0.3, 0, 11), 8);
  ASSERT_TRUE(plane);
  const auto centre = RegionPlaneCentroid(f, rig, *plane, 1.0);
  ASSERT_TRUE(centre);
  EXPECT_LT((*centre - poster.centre).norm(), 0.02);
  const double truth_az = std::atan2(poster.centre.x(), poster.centre.z());
  EXPECT_NEAR(std::atan2(centre->x(), centre->z()), truth_az, geometry::DegToRad(0.3));
  const double ray_az = WorldAzimuth(rig, Eigen::Matrix3d::Identity(), *RegionRayCentroid(f, rig));
  EXPECT_GT(std::abs(ray_az - truth_az), geometry::DegToRad(1.0));
  // A plane that falls to zero disparity inside the region is refused.
  DisparityPlane steep = *plane;
  steep.a = -1000.0;
  EXPECT_FALSE(RegionPlaneCentroid(f, rig, steep, 1.0));
}

// The plane's normal: the oblique poster's, and a floor's (vertical in the
// camera's y), both facing the camera.
TEST(DisparityPlaneNormal, IsTheNormalOfTheFittedSurface) {
  const StereoRig rig = Rig640();
  const Rectangle poster = ObliquePoster();
  const auto plane = FitDisparityPlane(PosterMatches(rig, poster, 40, 0.0, 0, 13), 8);
  ASSERT_TRUE(plane);
  const auto n = DisparityPlaneNormal(*plane, rig);
  ASSERT_TRUE(n);
  EXPECT_NEAR(n->norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(n->dot(poster.Normal())), 1.0, 1e-6);
  EXPECT_LT(n->dot(poster.centre), 0.0);  // towards the camera

  Rectangle floor;  // 0.5 m below the camera (camera y is down), 3 m ahead
  floor.centre = Eigen::Vector3d(0.0, 0.5, 3.0);
  floor.axis_u = Eigen::Vector3d::UnitX();
  floor.axis_v = Eigen::Vector3d::UnitZ();
  floor.half_u = floor.half_v = 0.5;
  const auto floor_plane = FitDisparityPlane(PosterMatches(rig, floor, 40, 0.0, 0, 17), 8);
  ASSERT_TRUE(floor_plane);
  const auto up = DisparityPlaneNormal(*floor_plane, rig);
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->y(), -1.0, 1e-6);  // camera -y: up, towards the camera above the floor
  EXPECT_FALSE(DisparityPlaneNormal(DisparityPlane{}, rig));
}

}  // namespace
}  // namespace salsa::stereo
