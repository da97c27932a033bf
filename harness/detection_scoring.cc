#include "harness/detection_scoring.h"

namespace salsa::harness {

FrameDetection ScoreDetection(DetectionAccumulator& acc, const saliency::DetectionResult& result,
                              const sim::StereoFrame& frame) {
  const cv::Size size = frame.object_ids.size();
  std::vector<cv::Mat> features;
  features.reserve(result.features.size());
  for (const auto& f : result.features)
    features.push_back(saliency::FullImageMask(f.mask, f.bbox, size));
  std::map<int, double> inside;
  for (const auto& v : frame.visible) inside[v.feature_index] = v.in_image_fraction;
  FrameDetection fd = acc.AddFrame(features, frame.object_ids, inside);

  std::vector<cv::Mat> candidates;
  std::vector<bool> selected;
  candidates.reserve(result.candidates.size());
  for (const auto& c : result.candidates) {
    candidates.push_back(saliency::FullImageMask(c.mask, c.bbox, size));
    selected.push_back(c.selected);
  }
  acc.AddCandidates(candidates, selected, frame.object_ids);
  return fd;
}

int TruthObjectOf(const saliency::SalientFeature& f, const cv::Mat& object_ids,
                  double min_overlap_frac) {
  const FeatureMatch m = MatchFeature(saliency::FullImageMask(f.mask, f.bbox, object_ids.size()),
                                      object_ids, min_overlap_frac);
  return m.true_positive ? m.object : -1;
}

}  // namespace salsa::harness
