// Uniformity maps (paper §2.3–2.4, Eq. 1–3).
//
// For channel c and candidate set K (visual-feature or background pixels):
//   w_i = |{p ∈ K : G_c(p) = i}| / |K_c|,   U_K,c(u,v) = Σ_i w_i exp(−d(G_c(u,v), i)² / 2σ_c²)
// d is |a − b| for S and V and the circular distance for H. K_c is K for S and V
// and K's hue-defined pixels for H; hue-undefined pixels get hue uniformity 0.
// U is computed as a per-frame lookup table LUT_K,c[g] (bins² work), then read per
// pixel: U(u,v) = LUT[G(u,v)].
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "core/saliency/detector_options.h"
#include "core/saliency/hsv.h"

namespace salsa::saliency {

// Weights w_i over bins values of a CV_8U or CV_16U channel, counting the pixels
// where mask (CV_8U, same size) is non-zero. Sum to 1, or all 0 when none count.
std::vector<double> HistogramWeights(const cv::Mat& channel, const cv::Mat& mask, int bins);

// LUT[g] = Σ_i w_i exp(−d(g, i)² / 2σ²), g and i in [0, weights.size()).
// circular: d is the distance on a circle of weights.size() bins (the hue).
std::vector<float> UniformityLut(const std::vector<double>& weights, double sigma, bool circular);

// Divides by the maximum (Eq. 3's per-channel normalisation); all-zero stays zero.
void NormaliseByMax(std::vector<float>& lut);

// out(u,v) = lut[channel(u,v)] where valid is non-zero (or everywhere when valid
// is empty), else 0. channel: CV_8U or CV_16U with values < lut.size(). CV_32F.
cv::Mat ApplyLut(const cv::Mat& channel, const std::vector<float>& lut, const cv::Mat& valid = {});

enum HsvChannel { kHue = 0, kSat = 1, kVal = 2 };

struct UniformityMaps {
  cv::Mat combined;                   // CV_32F in [0, 1]: Eq. 3 normalised by its maximum
  std::array<cv::Mat, 3> feature;     // CV_32F in [0, 1], H/S/V; only when asked
  std::array<cv::Mat, 3> background;  // CV_32F in [0, 1], H/S/V; only when asked
};

// Eq. 1–3: feature set = feature_mask != 0, background = the rest. Each LUT is
// divided by its maximum; U = max(0, Σ_c (U_feature,c − U_background,c)), then
// divided by its maximum. channel_maps: also fill feature/background (debug).
UniformityMaps ComputeUniformity(const HsvImage& hsv, const cv::Mat& feature_mask,
                                 const DetectorOptions& options, bool channel_maps);

}  // namespace salsa::saliency
