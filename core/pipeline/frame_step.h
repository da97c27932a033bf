// FrameStep: the per-frame algorithm of salsa, truth-free, in one place
// (DESIGN.md "Data flow"). A stereo pair in; out the detections (left image),
// the right image's SIFT on the region where their matches can lie, the
// stereo measurements and the observations (Measure), then the filter's update
// with them (Update). `run` and `detect-eval` call it; truth scoring, panels,
// logs and loop-closure evidence consume its result beside it, never inside.
//
// Threads: IsRepeat (and so Measure) keeps the last pair to recognise a frozen
// camera: one thread at a time, frames in order. MeasureNew and Detect are
// const and keep nothing: any number of threads may measure different pairs at
// once (`run` measures two frames at a time on two cores), with the numbers
// each pair gives on its own. The detector may use OpenCV's thread pool inside
// Detect (DetectorOptions::parallel).
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "core/features/frame_repeat.h"
#include "core/saliency/detection_types.h"
#include "core/saliency/detector_options.h"
#include "core/saliency/feature_detector.h"
#include "core/slam/ekf_slam.h"
#include "core/slam/update_summary.h"
#include "core/stereo/stereo_measurer.h"
#include "core/stereo/stereo_options.h"
#include "core/stereo/stereo_result.h"

namespace salsa::pipeline {

struct FrameMeasurement {
  // The pair was identical to the last one (a frozen camera): nothing else is
  // computed, and Update leaves the filter alone.
  bool repeated = false;
  saliency::DetectionResult detection;            // the left image's salient features
  stereo::StereoResult stereo;                    // one per detected feature, in order
  std::vector<stereo::Observation> observations;  // stereo.Observations()
  double stereo_ms = 0.0;                         // right-image SIFT and matching
};

class FrameStep {
 public:
  // Throws std::invalid_argument when the options are invalid (FeatureDetector).
  FrameStep(const saliency::DetectorOptions& detector, const stereo::StereoRig& rig,
            const stereo::StereoOptions& stereo);

  // The detection part alone (what `detect-eval` scores): the left image's
  // salient features, `debug` (when non-null) filled with the candidates and
  // every map. No repeat check, no stereo.
  saliency::DetectionResult Detect(const cv::Mat& left_bgr,
                                   saliency::DetectionDebug* debug = nullptr) const {
    return detector_.Detect(left_bgr, debug);
  }

  // Detection (with `debug` filled when non-null), right-image SIFT and
  // stereo matching of one pair: BGR images of one size. A pair that repeats
  // the one before (IsRepeat) gives `repeated` and nothing else.
  FrameMeasurement Measure(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                           saliency::DetectionDebug* debug = nullptr) {
    if (!IsRepeat(left_bgr, right_bgr)) return MeasureNew(left_bgr, right_bgr, debug);
    FrameMeasurement repeated;
    repeated.repeated = true;
    return repeated;
  }

  // Measure in two parts, for callers that measure several frames at once:
  // IsRepeat in frame order, then MeasureNew of each pair that is not, on any
  // thread. True when the pair equals, pixel for pixel, the one given last.
  bool IsRepeat(const cv::Mat& left_bgr, const cv::Mat& right_bgr) {
    return repeat_check_.IsRepeat(left_bgr, right_bgr);
  }
  FrameMeasurement MeasureNew(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                              saliency::DetectionDebug* debug = nullptr) const;

  // The filter's update with m.observations. `known_keys` (oracle ablations
  // only): one key per observation naming its object ("" for none), used in
  // place of data association. A repeated pair updates nothing (empty summary).
  static slam::UpdateSummary Update(slam::EkfSlam& ekf, const FrameMeasurement& m,
                                    const std::vector<std::string>* known_keys = nullptr);

  const saliency::FeatureDetector& detector() const { return detector_; }

 private:
  saliency::FeatureDetector detector_;
  stereo::StereoMeasurer measurer_;
  stereo::StereoOptions stereo_options_;
  features::RepeatedFrameCheck repeat_check_;
};

}  // namespace salsa::pipeline
