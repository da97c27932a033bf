#include "core/stereo/stereo_options.h"

#include <cmath>

namespace salsa::stereo {

std::optional<std::string> SiftOptions::Validate() const {
  if (max_features < 0) return "sift.max_features must be >= 0";
  if (octave_layers < 1) return "sift.octave_layers must be >= 1";
  if (!(contrast_threshold > 0.0)) return "sift.contrast_threshold must be > 0";
  if (!(edge_threshold > 0.0)) return "sift.edge_threshold must be > 0";
  if (!(sigma > 0.0)) return "sift.sigma must be > 0";
  return std::nullopt;
}

std::optional<std::string> StereoOptions::Validate() const {
  auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(std::isfinite(max_row_diff_px) && max_row_diff_px >= 0.0)) return "max_row_diff_px must be >= 0";
  if (!pos(min_disparity_px)) return "min_disparity_px must be > 0";
  if (!pos(max_disparity_px) || max_disparity_px < min_disparity_px)
    return "max_disparity_px must be >= min_disparity_px";
  if (!(ratio_test > 0.0 && ratio_test <= 1.0)) return "ratio_test must be in (0, 1]";
  if (!(max_descriptor_distance > 0.0)) return "max_descriptor_distance must be > 0";
  if (min_stereo_matches < 1) return "min_stereo_matches must be >= 1";
  if (plane_min_matches < 3) return "plane_min_matches must be >= 3";
  if (border_margin_px < -1) return "border_margin_px must be >= -1";
  if (!(min_range_m >= 0.0)) return "min_range_m must be >= 0";
  if (!(max_range_m > min_range_m)) return "max_range_m must be > min_range_m";
  if (!pos(disparity_sigma_px)) return "disparity_sigma_px must be > 0";
  if (!(std::isfinite(pixel_sigma_px) && pixel_sigma_px >= 0.0))
    return "pixel_sigma_px must be >= 0";
  if (!(std::isfinite(region_sigma_px) && region_sigma_px >= 0.0))
    return "region_sigma_px must be >= 0";
  if (!(std::isfinite(centroid_offset_weight) && centroid_offset_weight >= 0.0))
    return "centroid_offset_weight must be >= 0";
  if (!(std::isfinite(spread_weight) && spread_weight >= 0.0)) return "spread_weight must be >= 0";
  if (!pos(covariance_scale)) return "covariance_scale must be > 0";
  if (!(std::isfinite(range_sigma_floor_m) && range_sigma_floor_m >= 0.0))
    return "range_sigma_floor_m must be >= 0";
  if (!(std::isfinite(bearing_sigma_floor_rad) && bearing_sigma_floor_rad >= 0.0))
    return "bearing_sigma_floor_rad must be >= 0";
  return sift.Validate();
}

}  // namespace salsa::stereo
