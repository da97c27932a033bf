#include "harness/metrics/detection_metrics.h"

#include <cassert>
#include <limits>
#include <stdexcept>

#include "core/options_message.h"

namespace salsa::harness {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Ratio(int num, int den) {
  return den > 0 ? static_cast<double>(num) / den : kNaN;
}

}  // namespace

std::optional<std::string> DetectionOptions::Validate() const {
  if (!(min_overlap_frac > 0.0 && min_overlap_frac <= 1.0)) {
    return core::WithValue("min_overlap_frac must be in (0, 1]", min_overlap_frac);
  }
  if (!(min_area_px_vga >= 0.0)) {
    return core::WithValue("min_area_px_vga must be >= 0", min_area_px_vga);
  }
  if (!(min_inside_frac >= 0.0 && min_inside_frac <= 1.0)) {
    return core::WithValue("min_inside_frac must be in [0, 1]", min_inside_frac);
  }
  return std::nullopt;
}

double ScaledMinArea(cv::Size image_size, double min_area_px_vga) {
  return min_area_px_vga * (static_cast<double>(image_size.width) * image_size.height) /
         (640.0 * 480.0);
}

FeatureMatch MatchFeature(const cv::Mat& mask, const cv::Mat& object_ids, double min_overlap_frac) {
  assert(mask.type() == CV_8UC1 && object_ids.type() == CV_32SC1);
  assert(mask.size() == object_ids.size());
  std::map<int, int> counts;
  int total = 0;
  for (int r = 0; r < mask.rows; ++r) {
    const uchar* m = mask.ptr<uchar>(r);
    const int* id = object_ids.ptr<int>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (m[c] == 0) continue;
      ++total;
      if (id[c] >= 0) ++counts[id[c]];
    }
  }
  FeatureMatch match;
  int best = 0;
  for (const auto& [object, n] : counts) {  // ascending, strict > keeps the lower index on ties
    if (n > best) {
      best = n;
      match.object = object;
    }
  }
  if (total > 0) match.overlap_frac = static_cast<double>(best) / total;
  match.true_positive = match.object >= 0 && match.overlap_frac >= min_overlap_frac;
  return match;
}

DetectionAccumulator::DetectionAccumulator(const DetectionOptions& options) : options_(options) {
  assert(!options_.Validate());
}

FrameDetection DetectionAccumulator::AddFrame(const std::vector<cv::Mat>& feature_masks,
                                              const cv::Mat& object_ids,
                                              const std::map<int, double>& inside_frac) {
  assert(object_ids.type() == CV_32SC1);
  FrameDetection frame;
  std::map<int, int> area;
  for (int r = 0; r < object_ids.rows; ++r) {
    const int* id = object_ids.ptr<int>(r);
    for (int c = 0; c < object_ids.cols; ++c) {
      if (id[c] >= 0) ++area[id[c]];
    }
  }
  const double min_area = ScaledMinArea(object_ids.size(), options_.min_area_px_vga);
  for (const auto& [object, pixels] : area) {
    const auto it = inside_frac.find(object);
    if (it == inside_frac.end()) {
      throw std::invalid_argument("no inside fraction for visible object " +
                                  std::to_string(object));
    }
    if (pixels >= min_area && it->second >= options_.min_inside_frac) {
      frame.eligible_objects.push_back(object);
    }
  }
  std::map<int, bool> detected;
  for (const cv::Mat& mask : feature_masks) {
    const FeatureMatch m = MatchFeature(mask, object_ids, options_.min_overlap_frac);
    if (m.true_positive) {
      ++sums_.true_positive_features;
      detected[m.object] = true;
    }
    frame.features.push_back(m);
  }
  for (const int object : frame.eligible_objects) {
    ObjectRecall& o = sums_.per_object[object];
    ++o.frames_eligible;
    if (detected.count(object)) {
      ++o.frames_detected;
      frame.detected_objects.push_back(object);
    }
  }
  ++sums_.frames;
  sums_.features += static_cast<int>(feature_masks.size());
  sums_.objects_eligible += static_cast<int>(frame.eligible_objects.size());
  sums_.objects_detected += static_cast<int>(frame.detected_objects.size());
  return frame;
}

void DetectionAccumulator::AddCandidates(const std::vector<cv::Mat>& candidate_masks,
                                         const std::vector<bool>& selected,
                                         const cv::Mat& object_ids) {
  assert(candidate_masks.size() == selected.size());
  for (size_t i = 0; i < candidate_masks.size(); ++i) {
    const bool is_true =
        MatchFeature(candidate_masks[i], object_ids, options_.min_overlap_frac).true_positive;
    ++sums_.candidates;
    if (selected[i]) {
      ++sums_.candidates_kept;
      if (is_true) ++sums_.kept_true_features;
    } else {
      ++sums_.candidates_rejected;
      if (is_true) ++sums_.rejected_true_features;
    }
  }
}

void DetectionAccumulator::Add(const DetectionMetrics& d) {
  sums_.frames += d.frames;
  sums_.features += d.features;
  sums_.true_positive_features += d.true_positive_features;
  sums_.objects_eligible += d.objects_eligible;
  sums_.objects_detected += d.objects_detected;
  for (const auto& [object, o] : d.per_object) {
    ObjectRecall& mine = sums_.per_object[object];
    mine.frames_eligible += o.frames_eligible;
    mine.frames_detected += o.frames_detected;
  }
  sums_.candidates += d.candidates;
  sums_.candidates_kept += d.candidates_kept;
  sums_.candidates_rejected += d.candidates_rejected;
  sums_.rejected_true_features += d.rejected_true_features;
  sums_.kept_true_features += d.kept_true_features;
}

DetectionMetrics DetectionAccumulator::Result() const {
  DetectionMetrics m = sums_;
  m.detection_precision = Ratio(m.true_positive_features, m.features);
  m.detection_recall = Ratio(m.objects_detected, m.objects_eligible);
  m.features_per_frame = Ratio(m.features, m.frames);
  for (auto& [object, o] : m.per_object) o.recall = Ratio(o.frames_detected, o.frames_eligible);
  return m;
}

}  // namespace salsa::harness
