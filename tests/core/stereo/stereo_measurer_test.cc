#include "core/stereo/stereo_measurer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/geometry/angles.h"
#include "core/stereo/range_bearing.h"
#include "core/stereo/triangulation.h"
#include "sim/random.h"

namespace salsa::stereo {
namespace {

cv::Mat RandomDescriptor(sim::GaussianStream& rng) {
  cv::Mat d(1, 128, CV_32F);
  for (int i = 0; i < 128; ++i) d.at<float>(i) = static_cast<float>(std::abs(rng.Standard()));
  return d * (512.0 / cv::norm(d));  // OpenCV SIFT rows have norm ≈ 512
}

// Per-feature image noise: `shared_*` is drawn once per feature (all keypoints
// move together), `each_*` once per keypoint. u/v noise moves a keypoint in both
// images; d noise changes its disparity.
struct Noise {
  double shared_px = 0.0, shared_d_px = 0.0;
  double each_px = 0.0, each_d_px = 0.0;
  double descriptor = 3.0;  // per element, right copy only
};

// Builds a synthetic rectified pair of keypoint sets from known 3-D points.
class PairBuilder {
 public:
  PairBuilder(const StereoRig& rig, std::uint64_t seed) : rig_(rig), rng_(seed) {}

  // A fronto-parallel patch of n keypoints centred at c (left camera frame),
  // ±half_m wide. Returns the truth: component-wise median of the true points.
  Eigen::Vector3d AddFeature(int feature_index, const Eigen::Vector3d& c, int n, double half_m,
                             const Noise& noise = {}, double row_offset_px = 0.0,
                             bool negative_disparity = false) {
    FeatureKeypoints f;
    f.feature_index = feature_index;
    std::vector<double> xs, ys;
    const double su = noise.shared_px * rng_.Standard(), sv = noise.shared_px * rng_.Standard();
    const double sd = noise.shared_d_px * rng_.Standard();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = c + Eigen::Vector3d(half_m * (2 * rng_.Uniform01() - 1),
                                                    half_m * (2 * rng_.Uniform01() - 1), 0.0);
      xs.push_back(p.x());
      ys.push_back(p.y());
      const Eigen::Vector3d uvd = ProjectToUvd(rig_, p);
      const double u = uvd.x() + su + noise.each_px * rng_.Standard();
      const double v = uvd.y() + sv + noise.each_px * rng_.Standard();
      const double d = uvd.z() + sd + noise.each_d_px * rng_.Standard();
      const cv::Mat desc = RandomDescriptor(rng_);
      f.keypoints.emplace_back(static_cast<float>(u), static_cast<float>(v), 4.0f);
      f.descriptors.push_back(desc);
      cv::Mat right_desc = desc.clone();
      for (int k = 0; k < 128; ++k)
        right_desc.at<float>(k) += static_cast<float>(noise.descriptor * rng_.Standard());
      const double ur = negative_disparity ? u + d : u - d;
      right_kps_.emplace_back(static_cast<float>(ur), static_cast<float>(v + row_offset_px), 4.0f);
      right_desc_.push_back(right_desc);
    }
    features_.push_back(std::move(f));
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const size_t m = v.size() / 2;
      return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
    };
    return {median(xs), median(ys), c.z()};
  }

  // A right keypoint that copies an existing one's descriptor, at another column.
  void AddRightDuplicate(int right_index, double du_px) {
    cv::KeyPoint k = right_kps_[right_index];
    k.pt.x += static_cast<float>(du_px);
    right_kps_.push_back(k);
    right_desc_.push_back(right_desc_.row(right_index).clone());
  }

  void AddClutter(int n) {
    for (int i = 0; i < n; ++i) {
      right_kps_.emplace_back(static_cast<float>(640 * rng_.Uniform01()),
                              static_cast<float>(480 * rng_.Uniform01()), 4.0f);
      right_desc_.push_back(RandomDescriptor(rng_));
    }
  }

  const std::vector<FeatureKeypoints>& features() const { return features_; }
  std::vector<FeatureKeypoints>& mutable_features() { return features_; }
  const std::vector<cv::KeyPoint>& right_keypoints() const { return right_kps_; }
  const cv::Mat& right_descriptors() const { return right_desc_; }

  StereoResult Measure(const StereoMeasurer& m) const {
    return m.Measure(features_, right_kps_, right_desc_);
  }

 private:
  StereoRig rig_;
  sim::GaussianStream rng_;
  std::vector<FeatureKeypoints> features_;
  std::vector<cv::KeyPoint> right_kps_;
  cv::Mat right_desc_;
};

StereoRig MountedRig() {
  StereoRig rig;
  const Eigen::Matrix3d pitch =
      Eigen::AngleAxisd(geometry::DegToRad(4.0), Eigen::Vector3d::UnitY()).toRotationMatrix();
  rig.T_robot_left_camera.linear() = pitch * ForwardLookingRotation();
  rig.T_robot_left_camera.translation() = Eigen::Vector3d(0.12, 0.06, 0.45);
  return rig;
}

Eigen::Vector2d TruthRangeBearing(const StereoRig& rig, const Eigen::Vector3d& p_camera) {
  return RangeBearingOfPoint((rig.T_robot_left_camera * p_camera).head<2>());
}

struct Consistency {
  double nees_mean = 0.0;       // 2-D (range, bearing)
  double range_nes_mean = 0.0;  // range alone
  double within_3sigma = 0.0;   // fraction with |range error| < 3 σ_range
  int ok = 0;
};

Consistency RunTrials(const StereoRig& rig, const StereoOptions& options, const Noise& noise,
                      int trials, std::uint64_t seed) {
  const StereoMeasurer measurer(rig, options);
  sim::GaussianStream place(seed);
  Consistency c;
  for (int t = 0; t < trials; ++t) {
    PairBuilder pair(rig, seed * 1000 + t);
    const double Z = 1.5 + 4.5 * place.Uniform01();
    const double X = Z * 0.5 * (2 * place.Uniform01() - 1);
    const Eigen::Vector3d truth_camera = pair.AddFeature(0, {X, -0.2, Z}, 15, 0.25, noise);
    pair.AddClutter(40);
    const StereoResult r = pair.Measure(measurer);
    if (r.features[0].status != StereoStatus::kOk) continue;
    const Observation& o = *r.features[0].observation;
    const Eigen::Vector2d truth = TruthRangeBearing(rig, truth_camera);
    const Eigen::Vector2d e(o.range_m - truth.x(), geometry::WrapAngle(o.bearing_rad - truth.y()));
    c.nees_mean += e.dot(o.covariance.inverse() * e);
    c.range_nes_mean += e.x() * e.x() / o.covariance(0, 0);
    c.within_3sigma += std::abs(e.x()) < 3.0 * std::sqrt(o.covariance(0, 0));
    ++c.ok;
  }
  c.nees_mean /= c.ok;
  c.range_nes_mean /= c.ok;
  c.within_3sigma /= c.ok;
  return c;
}

StereoOptions NoFloors() {
  StereoOptions o;
  o.range_sigma_floor_m = 0.0;
  o.bearing_sigma_floor_rad = 0.0;
  return o;
}

TEST(StereoMeasurer, RecoversRangeAndBearingWithinThePropagatedUncertainty) {
  const StereoOptions o = NoFloors();
  const Noise noise{.shared_px = o.pixel_sigma_px, .shared_d_px = o.disparity_sigma_px};
  const Consistency c = RunTrials(MountedRig(), o, noise, 2000, 11);
  EXPECT_EQ(c.ok, 2000);
  EXPECT_NEAR(c.nees_mean, 2.0, 0.2);        // χ²(2): mean 2, sd of the mean ≈ 0.045
  EXPECT_NEAR(c.range_nes_mean, 1.0, 0.12);  // χ²(1): mean 1, sd of the mean ≈ 0.032
  EXPECT_GE(c.within_3sigma, 0.98);
}

TEST(StereoMeasurer, MedianOfIndependentMatchesIsConsistentUnderTheMedianModel) {
  StereoOptions o = NoFloors();
  o.covariance_model = PointCovarianceModel::kMedianOfMatches;
  o.median_space = MedianSpace::kPixelDisparity;
  const Noise noise{.each_px = o.pixel_sigma_px, .each_d_px = o.disparity_sigma_px};
  const Consistency c = RunTrials(MountedRig(), o, noise, 2000, 12);
  EXPECT_EQ(c.ok, 2000);
  EXPECT_NEAR(c.nees_mean, 2.0, 0.3);
  EXPECT_NEAR(c.range_nes_mean, 1.0, 0.15);
  EXPECT_GE(c.within_3sigma, 0.97);
}

TEST(StereoMeasurer, PixelDisparityMedianKeepsDepthNoiseOutOfTheBearing) {
  StereoOptions o = NoFloors();
  const Noise noise{.each_px = o.pixel_sigma_px, .each_d_px = o.disparity_sigma_px};
  o.median_space = MedianSpace::kPixelDisparity;
  const Consistency pixel = RunTrials(MountedRig(), o, noise, 500, 13);
  o.median_space = MedianSpace::kCameraPoint;
  const Consistency camera = RunTrials(MountedRig(), o, noise, 500, 13);
  // Single-point covariance: conservative in range, consistent in bearing.
  EXPECT_NEAR(pixel.nees_mean, 1.0, 0.3);
  EXPECT_LT(pixel.range_nes_mean, 0.5);
  // The component-wise median mixes keypoints and is far outside its covariance.
  EXPECT_GT(camera.nees_mean, 10.0);
}

TEST(StereoMeasurer, NoiseFreePairRecoversTheMedianPointExactly) {
  const StereoRig rig = MountedRig();
  PairBuilder pair(rig, 3);
  const Eigen::Vector3d truth = pair.AddFeature(7, {0.4, -0.1, 3.0}, 9, 0.2);
  pair.AddClutter(200);
  const StereoResult r = pair.Measure(StereoMeasurer(rig, StereoOptions{}));
  ASSERT_EQ(r.features.size(), 1u);
  ASSERT_EQ(r.features[0].status, StereoStatus::kOk);
  const Observation& o = *r.features[0].observation;
  EXPECT_LT((o.point_camera_m - truth).norm(), 1e-4);
  const Eigen::Vector2d rb = TruthRangeBearing(rig, truth);
  EXPECT_NEAR(o.range_m, rb.x(), 1e-4);
  EXPECT_NEAR(o.bearing_rad, rb.y(), 1e-5);
  EXPECT_NEAR(r.features[0].range_m, o.range_m, 1e-12);
  EXPECT_EQ(o.feature_index, 7);
  EXPECT_EQ(r.features[0].num_matches, 9);
}

TEST(StereoMeasurer, PointToTheRobotsLeftHasPositiveBearing) {
  const StereoRig rig;  // forward-looking at the robot origin
  PairBuilder pair(rig, 4);
  pair.AddFeature(0, {-1.0, 0.0, 3.0}, 6, 0.1);  // camera -x is the robot's left
  pair.AddFeature(1, {+1.0, 0.0, 3.0}, 6, 0.1);
  const StereoResult r = pair.Measure(StereoMeasurer(rig, StereoOptions{}));
  ASSERT_EQ(r.num_ok(), 2);
  EXPECT_GT(r.features[0].observation->bearing_rad, 0.2);
  EXPECT_LT(r.features[1].observation->bearing_rad, -0.2);
  EXPECT_NEAR(r.features[0].observation->range_m, std::hypot(1.0, 3.0), 0.02);
}

TEST(StereoMeasurer, RowConstraintRejectsAMatchOffByThreePixels) {
  const StereoRig rig;
  PairBuilder off(rig, 5);
  off.AddFeature(0, {0.0, 0.0, 3.0}, 6, 0.2, {}, /*row_offset_px=*/3.0);
  const StereoResult r = off.Measure(StereoMeasurer(rig, StereoOptions{}));
  EXPECT_EQ(r.features[0].status, StereoStatus::kTooFewMatches);
  EXPECT_EQ(r.features[0].num_matches, 0);
  EXPECT_FALSE(r.features[0].observation.has_value());

  PairBuilder near(rig, 5);
  near.AddFeature(0, {0.0, 0.0, 3.0}, 6, 0.2, {}, /*row_offset_px=*/1.0);
  EXPECT_EQ(near.Measure(StereoMeasurer(rig, StereoOptions{})).features[0].status,
            StereoStatus::kOk);
}

TEST(StereoMeasurer, RatioTestRejectsAmbiguousMatches) {
  const StereoRig rig;
  PairBuilder pair(rig, 6);
  pair.AddFeature(0, {0.0, 0.0, 3.0}, 6, 0.2);                  // disparity 20 px
  for (int i = 0; i < 6; ++i) pair.AddRightDuplicate(i, -8.0);  // same descriptor, d = 28 px
  const StereoResult r = pair.Measure(StereoMeasurer(rig, StereoOptions{}));
  EXPECT_EQ(r.features[0].status, StereoStatus::kTooFewMatches);
  EXPECT_EQ(r.features[0].num_matches, 0);
  EXPECT_EQ(r.features[0].num_with_candidates, 6);

  // The duplicates outside the disparity window are no competition.
  PairBuilder outside(rig, 6);
  outside.AddFeature(0, {0.0, 0.0, 3.0}, 6, 0.2);
  for (int i = 0; i < 6; ++i) outside.AddRightDuplicate(i, +25.0);  // d = -5 px
  EXPECT_EQ(outside.Measure(StereoMeasurer(rig, StereoOptions{})).features[0].status,
            StereoStatus::kOk);
}

TEST(StereoMeasurer, DistantDescriptorIsNoMatch) {
  const StereoRig rig;
  PairBuilder pair(rig, 6);
  pair.AddFeature(0, {0.0, 0.0, 3.0}, 4, 0.2, Noise{.descriptor = 40.0});  // L2 ≈ 450
  EXPECT_EQ(pair.Measure(StereoMeasurer(rig, StereoOptions{})).features[0].status,
            StereoStatus::kTooFewMatches);
}

TEST(StereoMeasurer, TooFewMatches) {
  const StereoRig rig;
  PairBuilder pair(rig, 7);
  pair.AddFeature(3, {0.0, 0.0, 3.0}, 2, 0.2);
  pair.AddClutter(100);
  const StereoResult r = pair.Measure(StereoMeasurer(rig, StereoOptions{}));
  ASSERT_EQ(r.features.size(), 1u);
  EXPECT_EQ(r.features[0].status, StereoStatus::kTooFewMatches);
  EXPECT_EQ(r.features[0].feature_index, 3);
  EXPECT_EQ(r.features[0].num_keypoints, 2);
  EXPECT_EQ(r.features[0].num_matches, 2);
  EXPECT_TRUE(std::isnan(r.features[0].range_m));
  EXPECT_TRUE(r.Observations().empty());
}

TEST(StereoMeasurer, TooFarAndTooClose) {
  const StereoRig rig;
  StereoOptions o;
  o.min_range_m = 1.0;
  o.max_range_m = 10.0;
  PairBuilder pair(rig, 8);
  pair.AddFeature(0, {0.0, 0.0, 12.0}, 5, 0.3);  // d = 5 px
  pair.AddFeature(1, {0.0, 0.0, 0.6}, 5, 0.05);  // d = 100 px
  pair.AddFeature(2, {0.0, 0.0, 5.0}, 5, 0.3);
  const StereoResult r = pair.Measure(StereoMeasurer(rig, o));
  EXPECT_EQ(r.features[0].status, StereoStatus::kTooFar);
  EXPECT_NEAR(r.features[0].range_m, 12.0, 1e-3);
  EXPECT_EQ(r.features[1].status, StereoStatus::kTooClose);
  EXPECT_NEAR(r.features[1].range_m, 0.6, 2e-3);
  EXPECT_EQ(r.features[2].status, StereoStatus::kOk);
  EXPECT_EQ(r.Count(StereoStatus::kTooFar), 1);
  EXPECT_EQ(r.Count(StereoStatus::kTooClose), 1);
  ASSERT_EQ(r.Observations().size(), 1u);
  EXPECT_EQ(r.Observations()[0].feature_index, 2);
}

TEST(StereoMeasurer, NegativeDisparityMatchesAreBehindTheCamera) {
  const StereoRig rig;
  PairBuilder pair(rig, 9);
  pair.AddFeature(0, {0.0, 0.0, 3.0}, 6, 0.2, {}, 0.0, /*negative_disparity=*/true);
  const StereoResult r = pair.Measure(StereoMeasurer(rig, StereoOptions{}));
  EXPECT_EQ(r.features[0].status, StereoStatus::kBehindCamera);
  EXPECT_EQ(r.features[0].num_matches, 0);
  EXPECT_EQ(r.features[0].num_negative_disparity_matches, 6);

  StereoOptions no_diagnosis;
  no_diagnosis.diagnose_negative_disparity = false;
  EXPECT_EQ(pair.Measure(StereoMeasurer(rig, no_diagnosis)).features[0].status,
            StereoStatus::kTooFewMatches);
}

TEST(StereoMeasurer, ObservationCarriesTheMatchedLeftDescriptors) {
  const StereoRig rig;
  PairBuilder pair(rig, 10);
  pair.AddFeature(4, {0.3, 0.1, 2.5}, 8, 0.2);
  // Two extra left keypoints with nothing to match on the right.
  FeatureKeypoints& f = pair.mutable_features()[0];
  sim::GaussianStream rng(99);
  for (int i = 0; i < 2; ++i) {
    f.keypoints.emplace_back(100.0f + 10 * i, 100.0f, 4.0f);
    f.descriptors.push_back(RandomDescriptor(rng));
  }
  const StereoResult r = pair.Measure(StereoMeasurer(rig, StereoOptions{}));
  ASSERT_EQ(r.features[0].status, StereoStatus::kOk);
  const Observation& o = *r.features[0].observation;
  EXPECT_EQ(r.features[0].num_keypoints, 10);
  EXPECT_EQ(r.features[0].num_matches, 8);
  ASSERT_EQ(o.descriptors.rows, 8);
  EXPECT_EQ(o.descriptors.cols, 128);
  EXPECT_EQ(o.descriptors.type(), CV_32F);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(cv::norm(o.descriptors.row(i), f.descriptors.row(i)), 0.0);
  // Each row's own triangulated point, robot frame (noise-free: on the patch's plane).
  ASSERT_EQ(o.row_points_robot_m.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const cv::Point2f& kp = f.keypoints[i].pt;
    const Eigen::Vector3d p = TriangulatePixel(rig, {kp.x, kp.y, rig.fx * rig.baseline_m / 2.5});
    EXPECT_NEAR((o.row_points_robot_m[i] - (rig.T_robot_left_camera * p).head<2>()).norm(), 0.0,
                1e-4);
  }
}

TEST(StereoMeasurer, ARightKeypointServesOneLeftKeypoint) {
  const StereoRig rig;
  PairBuilder pair(rig, 11);
  pair.AddFeature(0, {0.0, 0.0, 3.0}, 4, 0.2);
  // A left duplicate of keypoint 0, one pixel to the right: it finds the same right keypoint.
  FeatureKeypoints& f = pair.mutable_features()[0];
  cv::KeyPoint k = f.keypoints[0];
  k.pt.x += 1.0f;
  f.keypoints.push_back(k);
  f.descriptors.push_back(cv::Mat(f.descriptors.row(0) + 1.0f));
  StereoOptions o;
  EXPECT_EQ(pair.Measure(StereoMeasurer(rig, o)).features[0].num_matches, 4);
  o.unique_right_matches = false;
  EXPECT_EQ(pair.Measure(StereoMeasurer(rig, o)).features[0].num_matches, 5);
}

TEST(StereoMeasurer, EveryFeatureGetsAStatusInInputOrder) {
  const StereoRig rig;
  PairBuilder pair(rig, 12);
  pair.AddFeature(5, {-0.5, 0.0, 3.0}, 6, 0.2);
  pair.AddFeature(2, {0.5, 0.0, 4.0}, 6, 0.2);
  FeatureKeypoints empty;
  empty.feature_index = 9;
  pair.mutable_features().push_back(empty);
  const StereoResult r = pair.Measure(StereoMeasurer(rig, StereoOptions{}));
  ASSERT_EQ(r.features.size(), 3u);
  EXPECT_EQ(r.features[0].feature_index, 5);
  EXPECT_EQ(r.features[1].feature_index, 2);
  EXPECT_EQ(r.features[2].feature_index, 9);
  EXPECT_EQ(r.features[2].status, StereoStatus::kTooFewMatches);
  EXPECT_EQ(r.num_ok(), 2);
  EXPECT_EQ(r.num_right_keypoints, 12);

  // No right keypoints at all: still one status per feature.
  const StereoResult none = StereoMeasurer(rig, StereoOptions{}).Measure(pair.features(), {}, {});
  ASSERT_EQ(none.features.size(), 3u);
  EXPECT_EQ(none.Count(StereoStatus::kTooFewMatches), 3);
  EXPECT_TRUE(StereoMeasurer(rig, StereoOptions{}).Measure({}, {}, {}).features.empty());
}

// A feature whose keypoints cluster on one side of its region: the region's
// centroid, not the keypoints' median, gives the bearing; depth still comes from
// the matches; the disagreement between the two widens the bearing variance.
TEST(StereoMeasurer, RegionCentroidGivesTheBearingAndItsDisagreementWidensIt) {
  const StereoRig rig;
  PairBuilder pair(rig, 21);
  // Keypoints on a patch centred 0.2 m right of the object centre (0, 0, 4).
  pair.AddFeature(0, {0.2, 0.0, 4.0}, 15, 0.1);
  const Eigen::Vector3d centre_uvd = ProjectToUvd(rig, {0.0, 0.0, 4.0});
  const int cu = static_cast<int>(std::lround(centre_uvd.x()));
  const int cv = static_cast<int>(std::lround(centre_uvd.y()));
  FeatureKeypoints& f = pair.mutable_features()[0];
  f.bbox = cv::Rect(cu - 40, cv - 30, 81, 61);  // symmetric about the centre pixel
  f.mask = cv::Mat(61, 81, CV_8U, cv::Scalar(255));
  f.image_size = cv::Size(640, 480);
  const Eigen::Vector2d truth = TruthRangeBearing(rig, {0.0, 0.0, 4.0});

  StereoOptions o;
  o.centroid_offset_weight = 0.0;
  const StereoResult centroid = pair.Measure(StereoMeasurer(rig, o));
  ASSERT_EQ(centroid.features[0].status, StereoStatus::kOk);
  const Observation& c = *centroid.features[0].observation;
  EXPECT_NEAR(c.bearing_rad, truth.y(), 0.2 / rig.fx);  // centroid at a pixel centre
  EXPECT_NEAR(c.point_camera_m.z(), 4.0, 1e-3);         // depth from the matches
  EXPECT_NEAR(std::sqrt(c.covariance(1, 1)), o.region_sigma_px / rig.fx,
              0.1 * o.region_sigma_px / rig.fx);

  o.centroid_offset_weight = 1.0;
  // The result must outlive the reference (ASan: a reference into a temporary
  // StereoResult was read after its destruction).
  const StereoResult weighted = pair.Measure(StereoMeasurer(rig, o));
  const Observation& w = *weighted.features[0].observation;
  EXPECT_NEAR(w.bearing_rad, c.bearing_rad, 1e-12);
  const double offset_px = 0.2 * rig.fx / 4.0;  // ≈ |centroid - keypoint median|
  EXPECT_NEAR(std::sqrt(w.covariance(1, 1)) * rig.fx, std::hypot(o.region_sigma_px, offset_px),
              0.3 * offset_px);

  o.feature_point = FeaturePoint::kMatchedKeypoints;
  const StereoResult keypoints = pair.Measure(StereoMeasurer(rig, o));
  const Observation& k = *keypoints.features[0].observation;
  EXPECT_GT(std::abs(k.bearing_rad - truth.y()), 0.03);  // the patch's side, ≈ 0.05 rad
}

TEST(StereoMeasurer, RegionAtTheImageBorderIsRejected) {
  const StereoRig rig;
  PairBuilder pair(rig, 22);
  pair.AddFeature(0, {0.0, 0.0, 4.0}, 10, 0.2);
  pair.AddFeature(1, {0.0, 0.0, 4.0}, 10, 0.2);
  pair.mutable_features()[0].bbox = cv::Rect(5, 100, 200, 100);    // 5 px from the left edge
  pair.mutable_features()[1].bbox = cv::Rect(200, 100, 200, 100);  // well inside
  for (auto& f : pair.mutable_features()) f.image_size = cv::Size(640, 480);
  StereoOptions o;
  o.border_margin_px = 10;
  StereoResult r = pair.Measure(StereoMeasurer(rig, o));
  EXPECT_EQ(r.features[0].status, StereoStatus::kAtImageBorder);
  EXPECT_EQ(r.features[1].status, StereoStatus::kOk);
  o.border_margin_px = -1;  // off
  r = pair.Measure(StereoMeasurer(rig, o));
  EXPECT_EQ(r.features[0].status, StereoStatus::kOk);
  // Without an image size there is no border to test.
  pair.mutable_features()[0].image_size = cv::Size();
  EXPECT_EQ(pair.Measure(StereoMeasurer(rig, StereoOptions{})).features[0].status,
            StereoStatus::kOk);
}

// A noise-free match of a point (left camera frame): its left keypoint on f,
// its right keypoint with the same random descriptor.
struct ExactPair {
  std::vector<cv::KeyPoint> right;
  cv::Mat right_desc;

  void Add(const StereoRig& rig, sim::GaussianStream& rng, FeatureKeypoints& f,
           const Eigen::Vector3d& p_camera) {
    const Eigen::Vector3d uvd = ProjectToUvd(rig, p_camera);
    const cv::Mat desc = RandomDescriptor(rng);
    f.keypoints.emplace_back(static_cast<float>(uvd.x()), static_cast<float>(uvd.y()), 4.0f);
    f.descriptors.push_back(desc);
    right.emplace_back(static_cast<float>(uvd.x() - uvd.z()), static_cast<float>(uvd.y()), 4.0f);
    right_desc.push_back(desc);
  }
};

// Keypoints on a floor patch (horizontal, below the camera) and on a wall
// patch (upright, facing it): with max_surface_tilt_deg the floor's disparity
// plane is not upright, the wall's is; 90 tests nothing.
TEST(StereoMeasurer, AFeatureOnAFloorIsNotUpright) {
  const StereoRig rig = MountedRig();  // pitched 4 deg: the test is in the robot frame
  sim::GaussianStream rng(31);
  FeatureKeypoints floor, wall;
  floor.feature_index = 0;
  wall.feature_index = 1;
  ExactPair pair;
  const Eigen::Isometry3d T_camera_robot = rig.T_robot_left_camera.inverse();
  auto add = [&](FeatureKeypoints& f, const Eigen::Vector3d& p_robot) {
    pair.Add(rig, rng, f, T_camera_robot * p_robot);
  };
  for (int i = 0; i < 20; ++i) {
    const double a = rng.Uniform01(), b = rng.Uniform01();
    add(floor, {2.5 + 1.0 * a, -0.5 + 1.0 * b, 0.0});  // robot z = 0: the floor
    add(wall, {4.0, -0.5 + 1.0 * a, 0.6 + 0.8 * b});   // robot x = 4 m: a wall ahead
  }
  StereoOptions o;
  o.max_surface_tilt_deg = 45.0;
  const StereoResult r = StereoMeasurer(rig, o).Measure({floor, wall}, pair.right, pair.right_desc);
  EXPECT_EQ(r.features[0].status, StereoStatus::kNotUpright);
  EXPECT_FALSE(r.features[0].observation);
  EXPECT_EQ(r.features[1].status, StereoStatus::kOk);
  o.max_surface_tilt_deg = 90.0;
  EXPECT_EQ(
      StereoMeasurer(rig, o).Measure({floor, wall}, pair.right, pair.right_desc).features[0].status,
      StereoStatus::kOk);
}

// Keypoints of one feature at two depths 1 m apart (a plant, or a region on an
// object and the wall behind it) fit no plane: kNotPlanar with
// max_plane_rms_px; a flat patch fits within a fraction of a pixel.
TEST(StereoMeasurer, AFeatureAtTwoDepthsIsNotPlanar) {
  const StereoRig rig;
  sim::GaussianStream rng(37);
  FeatureKeypoints deep, flat;
  deep.feature_index = 0;
  flat.feature_index = 1;
  ExactPair pair;
  auto add = [&](FeatureKeypoints& f, const Eigen::Vector3d& p_camera) {
    pair.Add(rig, rng, f, p_camera);
  };
  for (int i = 0; i < 24; ++i) {
    const double a = rng.Uniform01() - 0.5, b = rng.Uniform01() - 0.5;
    add(deep, {-1.0 + 0.6 * a, 0.6 * b, i % 2 ? 2.0 : 3.0});  // interleaved depths
    add(flat, {1.0 + 0.6 * a, 0.6 * b, 2.5});
  }
  StereoOptions o;
  o.max_plane_rms_px = 1.0;
  const StereoResult r = StereoMeasurer(rig, o).Measure({deep, flat}, pair.right, pair.right_desc);
  EXPECT_EQ(r.features[0].status, StereoStatus::kNotPlanar);
  EXPECT_EQ(r.features[1].status, StereoStatus::kOk);
  o.max_plane_rms_px = 0.0;  // off
  EXPECT_EQ(
      StereoMeasurer(rig, o).Measure({deep, flat}, pair.right, pair.right_desc).features[0].status,
      StereoStatus::kOk);
}

TEST(StereoStatus, HasAName) {
  EXPECT_EQ(ToString(StereoStatus::kAtImageBorder), "at_image_border");
  EXPECT_EQ(ToString(StereoStatus::kNotUpright), "not_upright");
  EXPECT_EQ(ToString(StereoStatus::kNotPlanar), "not_planar");
  EXPECT_EQ(ToString(StereoStatus::kOk), "ok");
  EXPECT_EQ(ToString(StereoStatus::kBehindCamera), "behind_camera");
  EXPECT_EQ(ToString(StereoStatus::kTooFewMatches), "too_few_matches");
}

}  // namespace
}  // namespace salsa::stereo
