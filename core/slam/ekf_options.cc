#include "core/slam/ekf_options.h"

#include "core/options_message.h"

namespace salsa::slam {

using core::Closed;
using core::OpenLow;
using core::OutOfRange;

// Upper limits far above any physical robot's (an alpha of 1 is a noise sigma
// as large as the motion itself) that keep every covariance finite.
std::optional<std::string> EkfOptions::Validate() const {
  return core::FirstError({
      OutOfRange("alpha1", alpha1, Closed(0, 1)),
      OutOfRange("alpha2", alpha2, Closed(0, 1)),
      OutOfRange("alpha3", alpha3, Closed(0, 1)),
      OutOfRange("alpha4", alpha4, Closed(0, 1)),
      OutOfRange("min_rot_var_rad2", min_rot_var_rad2, Closed(0, 1)),
      OutOfRange("min_trans_var_m2", min_trans_var_m2, Closed(0, 1)),
      OutOfRange("trans_var_per_m", trans_var_per_m, Closed(0, 1)),
      OutOfRange("rot_var_per_m", rot_var_per_m, Closed(0, 1)),
      OutOfRange("rot_var_per_rad", rot_var_per_rad, Closed(0, 1)),
      OutOfRange("scale_bias_var_per_m", scale_bias_var_per_m, Closed(0, 1)),
      OutOfRange("heading_bias_var_per_m", heading_bias_var_per_m, Closed(0, 1)),
      OutOfRange("scale_bias_prior_sigma", scale_bias_prior_sigma, OpenLow(0, 1)),
      OutOfRange("heading_bias_prior_sigma_rad_per_m", heading_bias_prior_sigma_rad_per_m,
                 OpenLow(0, 1)),
  });
}

}  // namespace salsa::slam
