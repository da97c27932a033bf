#include "core/saliency/detector_options.h"

#include "core/options_message.h"

namespace salsa::saliency {

using core::Closed;
using core::OpenLow;
using core::OutOfRange;
using core::WithValue;

// Each limit keeps the work a value asks for bounded at the largest image
// (4096 x 4096 px): kernels, rings and sigmas of at most a few hundred px.
std::optional<std::string> DetectorOptions::Validate() const {
  const DetectorOptions& o = *this;
  constexpr double kMaxImagePx = 4096.0 * 4096.0;
  if (auto e = core::FirstError({
          o.sift.Validate("sift_"),
          OutOfRange("cluster_link_frac", o.cluster_link_frac, OpenLow(0, 1)),
          OutOfRange("min_cluster_keypoints", o.min_cluster_keypoints, Closed(1, 100000)),
          OutOfRange("cluster_core_neighbours", o.cluster_core_neighbours, Closed(1, 1000)),
          OutOfRange("hull_margin_px", o.hull_margin_px, Closed(0, 1000)),
          OutOfRange("canny_low", o.canny_low, Closed(0, 100000)),
          OutOfRange("close_kernel_px", o.close_kernel_px, Closed(1, 255)),
          OutOfRange("min_contour_area_px", o.min_contour_area_px, Closed(0, kMaxImagePx)),
          OutOfRange("max_contour_area_frac", o.max_contour_area_frac, OpenLow(0, 1)),
          OutOfRange("contour_attach_frac", o.contour_attach_frac, OpenLow(0, 1)),
          OutOfRange("contour_texture_frac", o.contour_texture_frac, Closed(0, 1)),
          OutOfRange("contour_texture_max_vertices", o.contour_texture_max_vertices,
                     Closed(0, 1000)),
          OutOfRange("contour_only_max_vertices", o.contour_only_max_vertices, Closed(0, 1000)),
          OutOfRange("contour_only_upright_tol_deg", o.contour_only_upright_tol_deg, Closed(0, 90)),
          OutOfRange("contour_only_min_interior_std", o.contour_only_min_interior_std,
                     Closed(0, 255)),
          OutOfRange("contour_only_min_interior_chroma_std", o.contour_only_min_interior_chroma_std,
                     Closed(0, 1)),
          OutOfRange("contour_only_max_cluster_frac", o.contour_only_max_cluster_frac,
                     Closed(0, 1)),
          OutOfRange("min_saturation_for_hue", o.min_saturation_for_hue, Closed(0, 255)),
          OutOfRange("sigma_hue_deg", o.sigma_hue_deg, OpenLow(0, 360)),
          OutOfRange("sigma_sat", o.sigma_sat, OpenLow(0, 255)),
          OutOfRange("sigma_val", o.sigma_val, OpenLow(0, 255)),
          OutOfRange("entropy_levels", o.entropy_levels, Closed(2, 255)),
          OutOfRange("min_region_px", o.min_region_px, Closed(1, kMaxImagePx)),
          OutOfRange("sigma_entropy_frac", o.sigma_entropy_frac, Closed(0.001, 1)),
          OutOfRange("ring_px", o.ring_px, Closed(1, 500)),
          OutOfRange("min_contrast_ratio", o.min_contrast_ratio, Closed(0, 1e6)),
          OutOfRange("min_saliency", o.min_saliency, Closed(0, 1)),
          OutOfRange("min_surround_frac", o.min_surround_frac, Closed(0, 1)),
      }))
    return e;
  if (!(o.canny_high >= o.canny_low && o.canny_high <= 100000))
    return WithValue("canny_high must be in [canny_low, 100000]", o.canny_high);
  if (o.contour_levels != ContourLevels::kOuter && o.contour_levels != ContourLevels::kAll)
    return WithValue("contour_levels must be a ContourLevels", static_cast<int>(o.contour_levels));
  if (o.candidate_form != CandidateForm::kUnion && o.candidate_form != CandidateForm::kSplit)
    return WithValue("candidate_form must be a CandidateForm", static_cast<int>(o.candidate_form));
  if (o.entropy_mode != EntropyMode::kWeighted && o.entropy_mode != EntropyMode::kNormalisedShannon)
    return WithValue("entropy_mode must be an EntropyMode", static_cast<int>(o.entropy_mode));
  if (static_cast<int>(o.saliency_source) < static_cast<int>(SaliencySource::kPaper) ||
      static_cast<int>(o.saliency_source) > static_cast<int>(SaliencySource::kFineGrained))
    return WithValue("saliency_source must be a SaliencySource",
                     static_cast<int>(o.saliency_source));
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
  o.min_surround_frac = 0.0;
  o.contour_texture_frac = 0.0;
  o.contour_texture_max_vertices = 0;
  o.contour_only_max_vertices = 0;
  o.contour_only_upright_tol_deg = 0.0;
  o.contour_only_min_interior_std = 0.0;
  o.contour_only_min_interior_chroma_std = 0.0;
  o.contour_only_max_cluster_frac = 1.0;
  return o;
}

}  // namespace salsa::saliency
