#include "core/slam/slam_options.h"

#include <cmath>

namespace salsa::slam {
namespace {

std::string Num(double v) { return std::to_string(v); }

}  // namespace

std::optional<std::string> SlamOptions::Validate() const {
  if (auto e = ekf.Validate()) return "ekf." + *e;
  if (!std::isfinite(association_gate_chi2) || association_gate_chi2 <= 0.0) {
    return "association_gate_chi2 must be > 0 (got " + Num(association_gate_chi2) + ")";
  }
  if (!std::isfinite(new_landmark_gate_chi2) || new_landmark_gate_chi2 < association_gate_chi2) {
    return "new_landmark_gate_chi2 must be finite and >= association_gate_chi2 (got " +
           Num(new_landmark_gate_chi2) + ")";
  }
  if (min_descriptor_matches < 0) {
    return "min_descriptor_matches must be >= 0 (got " + std::to_string(min_descriptor_matches) + ")";
  }
  if (new_landmark_max_gated_matches < -1 ||
      (min_descriptor_matches > 0 && new_landmark_max_gated_matches >= min_descriptor_matches)) {
    return "new_landmark_max_gated_matches must be -1 or in [0, min_descriptor_matches) (got " +
           std::to_string(new_landmark_max_gated_matches) + ")";
  }
  if (!(descriptor_ratio > 0.0 && descriptor_ratio <= 1.0)) {
    return "descriptor_ratio must be in (0, 1] (got " + Num(descriptor_ratio) + ")";
  }
  if (!(anchor_gate_chi2 == -1.0 || (std::isfinite(anchor_gate_chi2) && anchor_gate_chi2 > 0.0))) {
    return "anchor_gate_chi2 must be -1 (off) or > 0 (got " + Num(anchor_gate_chi2) + ")";
  }
  if (max_descriptors_per_landmark < 1) {
    return "max_descriptors_per_landmark must be >= 1 (got " +
           std::to_string(max_descriptors_per_landmark) + ")";
  }
  if (anchor_descriptors_per_landmark < 0 ||
      anchor_descriptors_per_landmark > max_descriptors_per_landmark) {
    return "anchor_descriptors_per_landmark must be in [0, max_descriptors_per_landmark] (got " +
           std::to_string(anchor_descriptors_per_landmark) + ")";
  }
  if (min_new_landmark_descriptors < 0) {
    return "min_new_landmark_descriptors must be >= 0 (got " +
           std::to_string(min_new_landmark_descriptors) + ")";
  }
  if (!std::isfinite(min_new_landmark_range_m) || min_new_landmark_range_m < 0.0) {
    return "min_new_landmark_range_m must be finite and >= 0 (got " + Num(min_new_landmark_range_m) + ")";
  }
  if (!(max_new_landmark_range_m > min_new_landmark_range_m)) {
    return "max_new_landmark_range_m must be > min_new_landmark_range_m (got " +
           Num(max_new_landmark_range_m) + ")";
  }
  if (!std::isfinite(loop_min_travel_m) || loop_min_travel_m < 0.0) {
    return "loop_min_travel_m must be finite and >= 0 (got " + Num(loop_min_travel_m) + ")";
  }
  return std::nullopt;
}

}  // namespace salsa::slam
