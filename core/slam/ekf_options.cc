#include "core/slam/ekf_options.h"

#include <cmath>

namespace salsa::slam {
namespace {

std::optional<std::string> NonNegative(const char* name, double v) {
  if (!std::isfinite(v) || v < 0.0) {
    return std::string(name) + " must be finite and >= 0 (got " + std::to_string(v) + ")";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> EkfOptions::Validate() const {
  for (const auto& [name, v] : {std::pair{"alpha1", alpha1}, std::pair{"alpha2", alpha2},
                                std::pair{"alpha3", alpha3}, std::pair{"alpha4", alpha4},
                                std::pair{"min_rot_var_rad2", min_rot_var_rad2},
                                std::pair{"min_trans_var_m2", min_trans_var_m2},
                                std::pair{"trans_var_per_m", trans_var_per_m},
                                std::pair{"rot_var_per_m", rot_var_per_m},
                                std::pair{"rot_var_per_rad", rot_var_per_rad},
                                std::pair{"scale_bias_var_per_m", scale_bias_var_per_m},
                                std::pair{"heading_bias_var_per_m", heading_bias_var_per_m}}) {
    if (auto e = NonNegative(name, v)) return e;
  }
  for (const auto& [name, v] :
       {std::pair{"scale_bias_prior_sigma", scale_bias_prior_sigma},
        std::pair{"heading_bias_prior_sigma_rad_per_m", heading_bias_prior_sigma_rad_per_m}}) {
    if (!std::isfinite(v) || v <= 0.0) {
      return std::string(name) + " must be finite and > 0 (got " + std::to_string(v) + ")";
    }
  }
  return std::nullopt;
}

}  // namespace salsa::slam
