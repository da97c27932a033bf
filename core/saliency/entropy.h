// Entropy maps (paper §3, Eq. 4).
//
// Per channel: quantise into entropy_levels levels; connected equal-level regions
// with at least min_region_px pixels give centre points (their centroids). For
// centre i and its neighbours j ≠ i within 3σ_e (found with a uniform grid):
//   p_j = exp(−d_j² / 2σ_e²),   E_i = −Σ_j p_j ln p_j            (kWeighted)
// or, with q_j = p_j / Σ_k p_k over the neighbours and i itself (p_i = 1),
//   E_i = −Σ_j q_j ln q_j                                          (kNormalisedShannon).
// Each region is painted with its E_i; smaller regions and hue-undefined pixels get
// 0. With scale_large_region_entropy (a choice beyond the paper) a region larger
// than the neighbourhood disc A = π(3σ_e)² is painted with E_i · A / area: its one
// centre stands for the whole region, so a big flat wall whose centroid happens to
// lie near a textured poster does not take the poster's entropy. The channel map is divided by its
// maximum; combined = normalise(E_H + E_S + E_V).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "core/saliency/detector_options.h"
#include "core/saliency/hsv.h"

namespace salsa::saliency {

// level = value · levels / bins (CV_8U); kExcludedLevel where valid is zero (if
// valid is not empty). channel: CV_8U or CV_16U with values < bins.
cv::Mat QuantiseLevels(const cv::Mat& channel, int bins, int levels, const cv::Mat& valid = {});

// E_i for every centre (Eq. 4); sigma_px > 0.
std::vector<double> CentreEntropies(const std::vector<cv::Point2d>& centres, double sigma_px,
                                    EntropyMode mode);

// One channel's entropy map from its levels image (CV_8U, see QuantiseLevels):
// CV_32F in [0, 1].
cv::Mat EntropyMap(const cv::Mat& levels, int min_region_px, double sigma_px, EntropyMode mode,
                   bool scale_large_regions = false);

struct EntropyMaps {
  cv::Mat combined;                // CV_32F in [0, 1]
  std::array<cv::Mat, 3> channel;  // CV_32F in [0, 1], H/S/V; only when asked
};

// σ_e = sigma_entropy_frac × image width. Hue is quantised on the circle's bins
// 0..359 and hue-undefined pixels are excluded. The levels are read through a
// table during labelling and the channels are added run by run, so only the
// combined map is allocated unless channel_maps (debug) asks for the three others.
EntropyMaps ComputeEntropy(const HsvImage& hsv, const DetectorOptions& options,
                           bool channel_maps = false);

}  // namespace salsa::saliency
