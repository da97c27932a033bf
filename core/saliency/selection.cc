#include "core/saliency/selection.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace salsa::saliency {
namespace {

struct Means {
  double in = 0.0, out = 0.0;
  double surround_frac = 1.0;  // ring pixels inside the image / the unclipped ring's
};

// Pixels of dilate(mask) \ mask on a canvas that holds the whole dilation.
long UnclippedRingPx(const Candidate& c, const cv::Mat& kernel, int ring) {
  cv::Mat canvas = cv::Mat::zeros(c.bbox.height + 2 * ring, c.bbox.width + 2 * ring, CV_8U);
  c.mask.copyTo(canvas(cv::Rect(ring, ring, c.bbox.width, c.bbox.height)));
  cv::Mat grown;
  cv::dilate(canvas, grown, kernel);
  return static_cast<long>(cv::countNonZero(grown)) - cv::countNonZero(canvas);
}

// Mean saliency inside the candidate and on its ring, in a bbox-local window.
Means RegionAndRingMeans(const Candidate& c, const cv::Mat& sal, const cv::Mat& kernel, int ring) {
  const cv::Rect image(0, 0, sal.cols, sal.rows);
  const cv::Rect whole(c.bbox.x - ring, c.bbox.y - ring, c.bbox.width + 2 * ring,
                       c.bbox.height + 2 * ring);
  const cv::Rect roi = whole & image;
  cv::Mat inside = cv::Mat::zeros(roi.size(), CV_8U);
  c.mask.copyTo(inside(cv::Rect(c.bbox.x - roi.x, c.bbox.y - roi.y, c.bbox.width, c.bbox.height)));
  cv::Mat grown;
  cv::dilate(inside, grown, kernel);
  const cv::Mat window = sal(roi);
  double sum_in = 0.0, sum_out = 0.0;
  long n_in = 0, n_out = 0;
  for (int r = 0; r < roi.height; ++r) {
    const float* s = window.ptr<float>(r);
    const uchar* a = inside.ptr<uchar>(r);
    const uchar* g = grown.ptr<uchar>(r);
    for (int x = 0; x < roi.width; ++x) {
      if (a[x]) {
        sum_in += s[x];
        ++n_in;
      } else if (g[x]) {
        sum_out += s[x];
        ++n_out;
      }
    }
  }
  Means m{n_in > 0 ? sum_in / n_in : 0.0, n_out > 0 ? sum_out / n_out : 0.0};
  if (roi != whole) {  // the ring reaches past the image: how much of it is left
    const long full = UnclippedRingPx(c, kernel, ring);
    m.surround_frac = full > 0 ? static_cast<double>(n_out) / static_cast<double>(full) : 0.0;
  }
  return m;
}

std::vector<cv::Point> OuterContour(const cv::Mat& local_mask, cv::Point offset) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(local_mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE,
                   offset);
  if (contours.empty()) return {};
  auto largest = std::max_element(
      contours.begin(), contours.end(),
      [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
  return *largest;
}

}  // namespace

DetectionResult SelectCandidates(const Candidates& candidates, const cv::Mat& saliency,
                                 const DetectorOptions& options, StageTimings* timings) {
  const auto t0 = std::chrono::steady_clock::now();
  if (saliency.size() != candidates.labels.size()) {
    throw std::invalid_argument(
        "SelectCandidates: saliency map is " + std::to_string(saliency.cols) + "x" +
        std::to_string(saliency.rows) + ", candidates are " +
        std::to_string(candidates.labels.cols) + "x" + std::to_string(candidates.labels.rows));
  }
  cv::Mat sal;
  if (saliency.type() == CV_32FC1) {
    sal = saliency;
  } else if (saliency.type() == CV_8UC1) {
    saliency.convertTo(sal, CV_32F, 1.0 / 255.0);
  } else {
    throw std::invalid_argument(
        "SelectCandidates: saliency map must be CV_32FC1 in [0, 1] or "
        "CV_8UC1, got type " +
        std::to_string(saliency.type()));
  }
  const int ring = options.ring_px;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * ring + 1, 2 * ring + 1});

  DetectionResult result;
  result.num_keypoints = static_cast<int>(candidates.keypoints.size());
  result.num_candidates = static_cast<int>(candidates.regions.size());
  result.candidates.reserve(candidates.regions.size());
  for (size_t k = 0; k < candidates.regions.size(); ++k) {
    const Candidate& c = candidates.regions[k];
    const Means m = RegionAndRingMeans(c, sal, kernel, ring);
    ScoredCandidate s;
    s.bbox = c.bbox;
    s.mask = c.mask;
    s.area_px = c.area_px;
    s.s_in = m.in;
    s.s_out = m.out;
    s.ratio = m.in / std::max(m.out, kMinRingSaliency);
    s.surround_frac = m.surround_frac;
    s.selected = s.s_in >= options.min_contrast_ratio * s.s_out && s.s_in >= options.min_saliency &&
                 s.surround_frac >= options.min_surround_frac;
    result.candidates.push_back(s);
    if (!s.selected) continue;

    SalientFeature f;
    f.mask = c.mask;
    f.bbox = c.bbox;
    f.contour = OuterContour(c.mask, c.bbox.tl());
    f.keypoints.reserve(c.keypoint_indices.size());
    f.descriptors.create(static_cast<int>(c.keypoint_indices.size()), 128, CV_32F);
    for (size_t i = 0; i < c.keypoint_indices.size(); ++i) {
      const int kp = c.keypoint_indices[i];
      f.keypoints.push_back(candidates.keypoints[kp]);
      candidates.descriptors.row(kp).copyTo(f.descriptors.row(static_cast<int>(i)));
    }
    f.s_in = s.s_in;
    f.s_out = s.s_out;
    f.ratio = s.ratio;
    f.candidate_index = static_cast<int>(k);
    result.features.push_back(std::move(f));
  }
  result.num_selected = static_cast<int>(result.features.size());
  if (timings != nullptr) {
    timings->selection_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return result;
}

}  // namespace salsa::saliency
