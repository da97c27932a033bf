#include "core/stereo/stereo_options.h"

#include "core/options_message.h"

namespace salsa::stereo {

using core::Closed;
using core::OpenLow;
using core::OutOfRange;
using core::WithValue;

// Pixel limits are those of the largest image (4096 px); sigmas and weights
// are bounded so that no product of them overflows a covariance.
std::optional<std::string> StereoOptions::Validate() const {
  if (auto e =
          core::FirstError({OutOfRange("max_row_diff_px", max_row_diff_px, Closed(0, 4096)),
                            OutOfRange("min_disparity_px", min_disparity_px, OpenLow(0, 4096))}))
    return e;
  if (!(max_disparity_px >= min_disparity_px && max_disparity_px <= 4096))
    return WithValue("max_disparity_px must be in [min_disparity_px, 4096]", max_disparity_px);
  if (auto e = core::FirstError(
          {OutOfRange("ratio_test", ratio_test, OpenLow(0, 1)),
           OutOfRange("max_descriptor_distance", max_descriptor_distance, OpenLow(0, 10000)),
           OutOfRange("min_stereo_matches", min_stereo_matches, Closed(1, 10000)),
           OutOfRange("plane_min_matches", plane_min_matches, Closed(3, 10000)),
           OutOfRange("border_margin_px", border_margin_px, Closed(-1, 4096)),
           OutOfRange("max_surface_tilt_deg", max_surface_tilt_deg, Closed(0, 90)),
           OutOfRange("max_plane_rms_px", max_plane_rms_px, Closed(0, 100)),
           OutOfRange("min_range_m", min_range_m, Closed(0, 1000))}))
    return e;
  if (!(max_range_m > min_range_m && max_range_m <= 1000))
    return WithValue("max_range_m must be in (min_range_m, 1000]", max_range_m);
  if (auto e = core::FirstError(
          {OutOfRange("disparity_sigma_px", disparity_sigma_px, OpenLow(0, 100)),
           OutOfRange("pixel_sigma_px", pixel_sigma_px, Closed(0, 100)),
           OutOfRange("region_sigma_px", region_sigma_px, Closed(0, 100)),
           OutOfRange("centroid_offset_weight", centroid_offset_weight, Closed(0, 100)),
           OutOfRange("spread_weight", spread_weight, Closed(0, 100)),
           OutOfRange("covariance_scale", covariance_scale, OpenLow(0, 1e4)),
           OutOfRange("range_sigma_floor_m", range_sigma_floor_m, Closed(0, 10)),
           OutOfRange("bearing_sigma_floor_rad", bearing_sigma_floor_rad, Closed(0, 1))}))
    return e;
  return std::nullopt;
}

}  // namespace salsa::stereo
