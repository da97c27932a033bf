#include "core/slam/slam_options.h"

#include <cmath>

#include "core/options_message.h"

namespace salsa::slam {
std::optional<std::string> SlamOptions::Validate() const {
  if (auto e = ekf.Validate()) return "ekf." + *e;
  using core::Closed;
  using core::OpenLow;
  if (auto e = core::FirstError(
          {core::OutOfRange("association_gate_chi2", association_gate_chi2, OpenLow(0, 1e6)),
           core::OutOfRange("min_descriptor_matches", min_descriptor_matches, Closed(0, 10000)),
           core::OutOfRange("max_descriptors_per_landmark", max_descriptors_per_landmark,
                            Closed(1, 10000)),
           core::OutOfRange("min_new_landmark_descriptors", min_new_landmark_descriptors,
                            Closed(0, 10000)),
           core::OutOfRange("min_new_landmark_range_m", min_new_landmark_range_m, Closed(0, 1000)),
           core::OutOfRange("loop_min_travel_m", loop_min_travel_m, Closed(0, 1e6))}))
    return e;
  if (!(new_landmark_gate_chi2 >= association_gate_chi2 && new_landmark_gate_chi2 <= 1e6)) {
    return core::WithValue("new_landmark_gate_chi2 must be in [association_gate_chi2, 1e6]",
                           new_landmark_gate_chi2);
  }
  if (new_landmark_max_gated_matches < -1 ||
      (min_descriptor_matches > 0 && new_landmark_max_gated_matches >= min_descriptor_matches)) {
    return core::WithValue(
        "new_landmark_max_gated_matches must be -1 or in [0, min_descriptor_matches)",
        new_landmark_max_gated_matches);
  }
  if (track_min_descriptor_matches < -1 || track_min_descriptor_matches > min_descriptor_matches) {
    return core::WithValue(
        "track_min_descriptor_matches must be -1 (off) or in [0, "
        "min_descriptor_matches]",
        track_min_descriptor_matches);
  }
  if (!(track_max_travel_m > 0.0 && track_max_travel_m <= loop_min_travel_m)) {
    return core::WithValue("track_max_travel_m must be in (0, loop_min_travel_m]",
                           track_max_travel_m);
  }
  if (!(descriptor_ratio > 0.0 && descriptor_ratio <= 1.0)) {
    return core::WithValue("descriptor_ratio must be in (0, 1]", descriptor_ratio);
  }
  if (!(anchor_gate_chi2 == -1.0 || (anchor_gate_chi2 > 0.0 && anchor_gate_chi2 <= 1e6))) {
    return core::WithValue("anchor_gate_chi2 must be -1 (off) or in (0, 1e6]", anchor_gate_chi2);
  }
  if (!(anchored_covariance_scale > 0.0 && anchored_covariance_scale <= 1e3)) {
    return core::WithValue("anchored_covariance_scale must be in (0, 1000]",
                           anchored_covariance_scale);
  }
  if (anchor_descriptors_per_landmark < 0 ||
      anchor_descriptors_per_landmark > max_descriptors_per_landmark) {
    return core::WithValue(
        "anchor_descriptors_per_landmark must be in [0, max_descriptors_per_landmark]",
        anchor_descriptors_per_landmark);
  }
  if (!(max_new_landmark_range_m > min_new_landmark_range_m && max_new_landmark_range_m <= 1000)) {
    return core::WithValue("max_new_landmark_range_m must be in (min_new_landmark_range_m, 1000]",
                           max_new_landmark_range_m);
  }
  if (!(min_new_landmark_separation_m == -1.0 ||
        (min_new_landmark_separation_m > 0.0 && min_new_landmark_separation_m <= 100.0))) {
    return core::WithValue("min_new_landmark_separation_m must be -1 (off) or in (0, 100]",
                           min_new_landmark_separation_m);
  }
  if (!(separation_max_sight_angle_deg > 0.0 && separation_max_sight_angle_deg <= 180.0)) {
    return core::WithValue("separation_max_sight_angle_deg must be in (0, 180]",
                           separation_max_sight_angle_deg);
  }
  return std::nullopt;
}

}  // namespace salsa::slam
