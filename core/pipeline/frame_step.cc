#include "core/pipeline/frame_step.h"

#include <opencv2/imgproc.hpp>

#include <chrono>

#include "core/stereo/right_features.h"

namespace salsa::pipeline {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

FrameStep::FrameStep(const saliency::DetectorOptions& detector, const stereo::StereoRig& rig,
                     const stereo::StereoOptions& stereo)
    : detector_(detector), measurer_(rig, stereo), stereo_options_(stereo) {}

FrameMeasurement FrameStep::MeasureNew(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                                       saliency::DetectionDebug* debug) const {
  FrameMeasurement m;
  m.detection = Detect(left_bgr, debug);

  // SIFT on the part of the right image where the selected features' matches can lie.
  auto t0 = Clock::now();
  std::vector<cv::Rect> boxes;
  for (const auto& f : m.detection.features) boxes.push_back(f.bbox);
  const cv::Rect region =
      stereo::RightSearchRegion(boxes, right_bgr.size(), stereo_options_.max_disparity_px);
  cv::Mat right_grey;
  cv::cvtColor(right_bgr, right_grey, cv::COLOR_BGR2GRAY);
  const stereo::RightFeatures right =
      stereo::ComputeRightFeatures(right_grey, region, detector_.options().sift);

  std::vector<stereo::FeatureKeypoints> inputs;
  for (std::size_t i = 0; i < m.detection.features.size(); ++i) {
    const auto& f = m.detection.features[i];
    inputs.push_back({.feature_index = static_cast<int>(i),
                      .keypoints = f.keypoints,
                      .descriptors = f.descriptors,
                      .bbox = f.bbox,
                      .mask = f.mask,
                      .image_size = left_bgr.size()});
  }
  m.stereo = measurer_.Measure(inputs, right);
  m.observations = m.stereo.Observations();
  m.stereo_ms = MsSince(t0);
  return m;
}

slam::UpdateSummary FrameStep::Update(slam::EkfSlam& ekf, const FrameMeasurement& m,
                                      const std::vector<std::string>* known_keys) {
  if (m.repeated) return {};
  if (known_keys) return ekf.UpdateWithKnownAssociation(m.observations, *known_keys);
  return ekf.Update(m.observations);
}

}  // namespace salsa::pipeline
