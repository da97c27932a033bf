// A pure range-bearing world for the SLAM tests: point landmarks with synthetic
// SIFT-like descriptors, a robot driven through waypoints, Thrun odometry noise and
// a noisy range-bearing sensor, every noise source seeded (sim/random.h).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/angles.h"
#include "core/geometry/odometry_increment.h"
#include "core/geometry/pose2.h"
#include "core/slam/ekf_options.h"
#include "core/slam/motion_model.h"
#include "core/stereo/observation.h"
#include "sim/random.h"

namespace salsa::slam::testing {

using geometry::OdometryIncrement;
using geometry::Pose2;

// Random unit rows (128 floats): the descriptors of one object's keypoints.
inline cv::Mat RandomDescriptors(int rows, sim::GaussianStream& rng, int cols = 128) {
  cv::Mat d(rows, cols, CV_32F);
  for (int r = 0; r < rows; ++r) {
    double n2 = 0;
    for (int c = 0; c < cols; ++c) {
      d.at<float>(r, c) = static_cast<float>(rng.Standard());
      n2 += d.at<float>(r, c) * d.at<float>(r, c);
    }
    d.row(r) /= std::sqrt(n2);
  }
  return d;
}

// The same keypoints seen again: each row plus N(0, sigma) per element, renormalised.
inline cv::Mat NoisyCopy(const cv::Mat& base, double sigma, sim::GaussianStream& rng) {
  cv::Mat d = base.clone();
  for (int r = 0; r < d.rows; ++r) {
    double n2 = 0;
    for (int c = 0; c < d.cols; ++c) {
      d.at<float>(r, c) += static_cast<float>(sigma * rng.Standard());
      n2 += d.at<float>(r, c) * d.at<float>(r, c);
    }
    d.row(r) /= std::sqrt(n2);
  }
  return d;
}

inline stereo::Observation MakeObservation(double range_m, double bearing_rad,
                                           const Eigen::Matrix2d& R, const cv::Mat& descriptors) {
  stereo::Observation o;
  o.range_m = range_m;
  o.bearing_rad = geometry::WrapAngle(bearing_rad);
  o.covariance = R;
  o.descriptors = descriptors;
  return o;
}

// A noisy odometry reading of the true increment u: each component plus zero-mean
// Gaussian noise with the variances of ControlNoise(u) (the filter's own model).
inline OdometryIncrement NoisyOdometry(const OdometryIncrement& u, const EkfOptions& alphas,
                                       sim::GaussianStream& rng) {
  const Eigen::Matrix3d Q = ControlNoise(u, alphas);
  return {u.drot1_rad + std::sqrt(Q(0, 0)) * rng.Standard(),
          u.dtrans_m + std::sqrt(Q(1, 1)) * rng.Standard(),
          u.drot2_rad + std::sqrt(Q(2, 2)) * rng.Standard()};
}

struct SyntheticWorld {
  std::vector<Eigen::Vector2d> landmarks_m;
  std::vector<cv::Mat> descriptors;  // one base set per landmark
  double sigma_range_m = 0.05;
  double sigma_bearing_rad = geometry::DegToRad(1.0);
  double max_range_m = 6.0;
  double half_fov_rad = geometry::kPi;  // full circle unless narrowed
  double descriptor_noise = 0.02;

  Eigen::Matrix2d R() const {
    return Eigen::Vector2d(sigma_range_m * sigma_range_m, sigma_bearing_rad * sigma_bearing_rad)
        .asDiagonal();
  }

  // Observations of every landmark in range and field of view from the true pose;
  // keys[i] is the index of the landmark behind observation i.
  std::vector<stereo::Observation> Observe(const Pose2& truth, sim::GaussianStream& rng,
                                           std::vector<int>* keys) const {
    std::vector<stereo::Observation> out;
    for (size_t i = 0; i < landmarks_m.size(); ++i) {
      const Eigen::Vector2d d = truth.InverseTransform(landmarks_m[i]);
      const double r = d.norm(), b = std::atan2(d.y(), d.x());
      if (r > max_range_m || std::abs(b) > half_fov_rad) continue;
      out.push_back(MakeObservation(r + sigma_range_m * rng.Standard(),
                                    b + sigma_bearing_rad * rng.Standard(), R(),
                                    NoisyCopy(descriptors[i], descriptor_noise, rng)));
      if (keys) keys->push_back(static_cast<int>(i));
    }
    return out;
  }
};

// Landmarks on a ring of radius radius_m around centre, each with its own descriptors.
inline SyntheticWorld RingWorld(int count, double radius_m, sim::GaussianStream& rng,
                                Eigen::Vector2d centre = Eigen::Vector2d::Zero()) {
  SyntheticWorld w;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * geometry::kPi * i / count;
    w.landmarks_m.push_back(centre + radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
    w.descriptors.push_back(RandomDescriptors(12, rng));
  }
  return w;
}

// True increments driving a circle of radius radius_m, counter-clockwise, starting
// at (radius, 0) heading +y, in `steps` equal steps per lap.
inline std::vector<OdometryIncrement> CircleIncrements(double radius_m, int steps, int laps = 1) {
  std::vector<OdometryIncrement> out;
  const double dphi = 2.0 * geometry::kPi / steps;
  const double chord = 2.0 * radius_m * std::sin(dphi / 2.0);
  for (int i = 0; i < steps * laps; ++i) out.push_back({dphi / 2.0, chord, dphi / 2.0});
  return out;
}

}  // namespace salsa::slam::testing
