// What the detector produces: candidates (paper §2.1), selected salient features
// (§4.2), the funnel counts and stage timings, and on request the intermediate maps.
//
// Masks: every mask in a Candidate, ScoredCandidate or SalientFeature is
// bbox-local: CV_8U of size bbox.size(), 255 inside the region, 0 outside; pixel
// (x, y) of the mask is image pixel (bbox.x + x, bbox.y + y). FullImageMask pastes
// one into an image-sized mask.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace salsa::saliency {

struct Candidate {
  cv::Rect bbox;                      // image pixels
  cv::Mat mask;                       // CV_8U, bbox-local (see above)
  int area_px = 0;                    // pixels in mask
  std::vector<int> keypoint_indices;  // into Candidates::keypoints, keypoints inside the mask
};

// Output of ComputeCandidates (§2.1, Fig. 2).
struct Candidates {
  std::vector<cv::KeyPoint> keypoints;  // every SIFT keypoint of the image
  cv::Mat descriptors;                  // CV_32F, keypoints.size() × 128
  std::vector<Candidate> regions;       // the visual-feature candidates
  cv::Mat labels;        // CV_32S image-sized; 0 = background candidate, k + 1 = regions[k]
  cv::Mat feature_mask;  // CV_8U image-sized; 255 on visual-feature candidates (∪ of regions)
  cv::Mat cluster_mask;  // CV_8U image-sized; 255 on dilated keypoint-cluster hulls (Fig. 2a)
  cv::Mat contour_mask;  // CV_8U image-sized; 255 on kept filled contours (Fig. 2b)
  int num_clusters = 0;  // keypoint clusters with >= min_cluster_keypoints
  int num_contours = 0;  // outer contours inside the area bounds
};

// One visual-feature candidate after selection (§4.2).
struct ScoredCandidate {
  cv::Rect bbox;  // image pixels
  cv::Mat mask;   // CV_8U, bbox-local; shares Candidate::mask's data
  int area_px = 0;
  double s_in = 0.0;  // mean saliency over the region
  double s_out =
      0.0;  // mean saliency over the ring dilate(R, ring_px) \ R (0 if the ring is empty)
  double ratio = 0.0;          // s_in / max(s_out, kMinRingSaliency); finite
  double surround_frac = 1.0;  // share of the unclipped ring inside the image, [0, 1]
  bool selected = false;       // s_in >= min_contrast_ratio·s_out, s_in >= min_saliency and
                               // surround_frac >= min_surround_frac
};

inline constexpr double kMinRingSaliency = 1e-6;  // floor of s_out in ratio (no division by 0)

struct SalientFeature {
  cv::Mat mask;                         // CV_8U, bbox-local
  cv::Rect bbox;                        // image pixels
  std::vector<cv::Point> contour;       // outer boundary of the mask's largest part, image pixels
  std::vector<cv::KeyPoint> keypoints;  // SIFT keypoints inside the mask
  cv::Mat descriptors;                  // CV_32F, keypoints.size() × 128, rows match keypoints
  double s_in = 0.0, s_out = 0.0, ratio = 0.0;
  int candidate_index = -1;  // into DetectionResult::candidates
};

// Wall-clock milliseconds per detector stage: the one carrier of the detector's
// timings. Each stage function takes an optional StageTimings* and fills its
// own fields (ComputeCandidates: sift..components; ComputeSaliencyMap:
// hsv..saliency; SelectCandidates: selection); FeatureDetector::Detect passes
// one through all three, adds total_ms and returns it in DetectionResult.
struct StageTimings {
  double sift_ms = 0.0, clusters_ms = 0.0, contours_ms = 0.0, components_ms = 0.0;
  double hsv_ms = 0.0, uniformity_ms = 0.0, entropy_ms = 0.0, saliency_ms = 0.0;
  double selection_ms = 0.0, total_ms = 0.0;
};

struct DetectionResult {
  std::vector<SalientFeature> features;     // the selected candidates, in candidate order
  std::vector<ScoredCandidate> candidates;  // every visual-feature candidate, selected or not
  int num_keypoints = 0;                    // funnel: SIFT keypoints
  int num_candidates = 0;                   //         visual-feature candidates
  int num_selected = 0;                     //         selected features
  StageTimings timings;                     // ms, wall clock; filled by FeatureDetector::Detect
};

// The intermediate maps, filled only when Detect is given a DetectionDebug.
// CV_32F maps are in [0, 1]. Channel order H, S, V.
struct DetectionDebug {
  Candidates candidates;                         // keypoints, cluster/contour/feature masks, labels
  cv::Mat hue_deg, sat, val;                     // CV_16U degrees 0..359; CV_8U; CV_8U (Fig. 3)
  cv::Mat hue_defined;                           // CV_8U, 255 where hue is defined
  std::array<cv::Mat, 3> uniformity_feature;     // Eq. 1 per channel, LUT/max (Fig. 5, 6)
  std::array<cv::Mat, 3> uniformity_background;  // Eq. 2 per channel, LUT/max (Fig. 8, 9)
  cv::Mat uniformity_combined;                   // Eq. 3, normalised (Fig. 10)
  std::array<cv::Mat, 3> entropy;                // Eq. 4 per channel (Fig. 12)
  cv::Mat entropy_combined;                      // §3.2 (Fig. 13)
  cv::Mat saliency;                              // §4.1 (Fig. 14)
};

// Pastes a bbox-local mask into an image-sized CV_8U mask (0 elsewhere).
inline cv::Mat FullImageMask(const cv::Mat& local_mask, const cv::Rect& bbox, cv::Size image) {
  cv::Mat full = cv::Mat::zeros(image, CV_8U);
  local_mask.copyTo(full(bbox));
  return full;
}

}  // namespace salsa::saliency
