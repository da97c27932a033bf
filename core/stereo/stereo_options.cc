#include "core/stereo/stereo_options.h"

#include <cmath>

#include "core/options_message.h"

namespace salsa::stereo {

using core::WithValue;

std::optional<std::string> SiftOptions::Validate() const {
  if (max_features < 0) return WithValue("sift.max_features must be >= 0", max_features);
  if (octave_layers < 1) return WithValue("sift.octave_layers must be >= 1", octave_layers);
  if (!(contrast_threshold > 0.0))
    return WithValue("sift.contrast_threshold must be > 0", contrast_threshold);
  if (!(edge_threshold > 0.0)) return WithValue("sift.edge_threshold must be > 0", edge_threshold);
  if (!(sigma > 0.0)) return WithValue("sift.sigma must be > 0", sigma);
  return std::nullopt;
}

std::optional<std::string> StereoOptions::Validate() const {
  auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(std::isfinite(max_row_diff_px) && max_row_diff_px >= 0.0))
    return WithValue("max_row_diff_px must be >= 0", max_row_diff_px);
  if (!pos(min_disparity_px)) return WithValue("min_disparity_px must be > 0", min_disparity_px);
  if (!pos(max_disparity_px) || max_disparity_px < min_disparity_px)
    return WithValue("max_disparity_px must be >= min_disparity_px", max_disparity_px);
  if (!(ratio_test > 0.0 && ratio_test <= 1.0))
    return WithValue("ratio_test must be in (0, 1]", ratio_test);
  if (!(max_descriptor_distance > 0.0))
    return WithValue("max_descriptor_distance must be > 0", max_descriptor_distance);
  if (min_stereo_matches < 1)
    return WithValue("min_stereo_matches must be >= 1", min_stereo_matches);
  if (plane_min_matches < 3) return WithValue("plane_min_matches must be >= 3", plane_min_matches);
  if (border_margin_px < -1) return WithValue("border_margin_px must be >= -1", border_margin_px);
  if (!(min_range_m >= 0.0)) return WithValue("min_range_m must be >= 0", min_range_m);
  if (!(max_range_m > min_range_m))
    return WithValue("max_range_m must be > min_range_m", max_range_m);
  if (!pos(disparity_sigma_px))
    return WithValue("disparity_sigma_px must be > 0", disparity_sigma_px);
  if (!(std::isfinite(pixel_sigma_px) && pixel_sigma_px >= 0.0))
    return WithValue("pixel_sigma_px must be >= 0", pixel_sigma_px);
  if (!(std::isfinite(region_sigma_px) && region_sigma_px >= 0.0))
    return WithValue("region_sigma_px must be >= 0", region_sigma_px);
  if (!(std::isfinite(centroid_offset_weight) && centroid_offset_weight >= 0.0))
    return WithValue("centroid_offset_weight must be >= 0", centroid_offset_weight);
  if (!(std::isfinite(spread_weight) && spread_weight >= 0.0))
    return WithValue("spread_weight must be >= 0", spread_weight);
  if (!pos(covariance_scale)) return WithValue("covariance_scale must be > 0", covariance_scale);
  if (!(std::isfinite(range_sigma_floor_m) && range_sigma_floor_m >= 0.0))
    return WithValue("range_sigma_floor_m must be >= 0", range_sigma_floor_m);
  if (!(std::isfinite(bearing_sigma_floor_rad) && bearing_sigma_floor_rad >= 0.0))
    return WithValue("bearing_sigma_floor_rad must be >= 0", bearing_sigma_floor_rad);
  return sift.Validate();
}

}  // namespace salsa::stereo
