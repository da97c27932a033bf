#include "core/saliency/detector_options.h"

#include <cmath>
#include <sstream>

namespace salsa::saliency {
namespace {

template <typename T>
std::string Broken(const char* field, T value, const char* rule) {
  std::ostringstream s;
  s << "DetectorOptions." << field << " = " << value << ": " << rule;
  return s.str();
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

std::optional<std::string> DetectorOptions::Validate() const {
  const DetectorOptions& o = *this;
  if (o.sift_nfeatures < 0) return Broken("sift_nfeatures", o.sift_nfeatures, "must be >= 0");
  if (o.sift_octave_layers < 1)
    return Broken("sift_octave_layers", o.sift_octave_layers, "must be >= 1");
  if (!Finite(o.sift_contrast_threshold) || o.sift_contrast_threshold < 0.0)
    return Broken("sift_contrast_threshold", o.sift_contrast_threshold, "must be finite and >= 0");
  if (!Finite(o.sift_edge_threshold) || o.sift_edge_threshold <= 0.0)
    return Broken("sift_edge_threshold", o.sift_edge_threshold, "must be finite and > 0");
  if (!Finite(o.sift_sigma) || o.sift_sigma <= 0.0)
    return Broken("sift_sigma", o.sift_sigma, "must be finite and > 0");
  if (!Finite(o.cluster_link_frac) || o.cluster_link_frac <= 0.0 || o.cluster_link_frac > 1.0)
    return Broken("cluster_link_frac", o.cluster_link_frac, "must be in (0, 1]");
  if (o.min_cluster_keypoints < 1)
    return Broken("min_cluster_keypoints", o.min_cluster_keypoints, "must be >= 1");
  if (o.cluster_core_neighbours < 1)
    return Broken("cluster_core_neighbours", o.cluster_core_neighbours, "must be >= 1");
  if (!Finite(o.hull_margin_px) || o.hull_margin_px < 0.0)
    return Broken("hull_margin_px", o.hull_margin_px, "must be finite and >= 0");
  if (!Finite(o.canny_low) || o.canny_low < 0.0)
    return Broken("canny_low", o.canny_low, "must be finite and >= 0");
  if (!Finite(o.canny_high) || o.canny_high < o.canny_low)
    return Broken("canny_high", o.canny_high, "must be finite and >= canny_low");
  if (o.close_kernel_px < 1) return Broken("close_kernel_px", o.close_kernel_px, "must be >= 1");
  if (!Finite(o.min_contour_area_px) || o.min_contour_area_px < 0.0)
    return Broken("min_contour_area_px", o.min_contour_area_px, "must be finite and >= 0");
  if (!Finite(o.max_contour_area_frac) || o.max_contour_area_frac <= 0.0 ||
      o.max_contour_area_frac > 1.0)
    return Broken("max_contour_area_frac", o.max_contour_area_frac, "must be in (0, 1]");
  if (o.contour_levels != ContourLevels::kOuter && o.contour_levels != ContourLevels::kAll)
    return Broken("contour_levels", static_cast<int>(o.contour_levels), "is not a ContourLevels");
  if (o.candidate_form != CandidateForm::kUnion && o.candidate_form != CandidateForm::kSplit)
    return Broken("candidate_form", static_cast<int>(o.candidate_form), "is not a CandidateForm");
  if (!Finite(o.contour_attach_frac) || o.contour_attach_frac <= 0.0 || o.contour_attach_frac > 1.0)
    return Broken("contour_attach_frac", o.contour_attach_frac, "must be in (0, 1]");
  if (o.min_saturation_for_hue < 0 || o.min_saturation_for_hue > 255)
    return Broken("min_saturation_for_hue", o.min_saturation_for_hue, "must be in [0, 255]");
  if (!Finite(o.sigma_hue_deg) || o.sigma_hue_deg <= 0.0)
    return Broken("sigma_hue_deg", o.sigma_hue_deg, "must be finite and > 0");
  if (!Finite(o.sigma_sat) || o.sigma_sat <= 0.0)
    return Broken("sigma_sat", o.sigma_sat, "must be finite and > 0");
  if (!Finite(o.sigma_val) || o.sigma_val <= 0.0)
    return Broken("sigma_val", o.sigma_val, "must be finite and > 0");
  if (o.entropy_levels < 2 || o.entropy_levels > 255)
    return Broken("entropy_levels", o.entropy_levels, "must be in [2, 255]");
  if (o.min_region_px < 1) return Broken("min_region_px", o.min_region_px, "must be >= 1");
  if (!Finite(o.sigma_entropy_frac) || o.sigma_entropy_frac <= 0.0 || o.sigma_entropy_frac > 1.0)
    return Broken("sigma_entropy_frac", o.sigma_entropy_frac, "must be in (0, 1]");
  if (o.entropy_mode != EntropyMode::kWeighted &&
      o.entropy_mode != EntropyMode::kNormalisedShannon)
    return Broken("entropy_mode", static_cast<int>(o.entropy_mode), "is not an EntropyMode");
  if (o.ring_px < 1) return Broken("ring_px", o.ring_px, "must be >= 1");
  if (!Finite(o.min_contrast_ratio) || o.min_contrast_ratio < 0.0)
    return Broken("min_contrast_ratio", o.min_contrast_ratio, "must be finite and >= 0");
  if (!Finite(o.min_saliency) || o.min_saliency < 0.0 || o.min_saliency > 1.0)
    return Broken("min_saliency", o.min_saliency, "must be in [0, 1]");
  return std::nullopt;
}

DetectorOptions DetectorOptions::Paper() {
  DetectorOptions o;
  o.cluster_link_frac = 0.04;
  o.cluster_core_neighbours = 1;
  o.contour_levels = ContourLevels::kOuter;
  o.candidate_form = CandidateForm::kUnion;
  o.scale_large_region_entropy = false;
  o.min_contrast_ratio = 2.0;
  return o;
}

}  // namespace salsa::saliency
