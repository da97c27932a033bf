// EkfOptions: the filter's model of odometry noise (Thrun's odometry motion model).
#pragma once

#include <optional>
#include <string>

namespace salsa::slam {

// The control-space noise Q of one odometry increment u = (drot1, dtrans, drot2) is
// diagonal, with variances (Probabilistic Robotics, Table 5.6, variance form):
//   var(drot1)  = alpha1 * drot1^2 + alpha2 * dtrans^2 + min_rot_var_rad2
//   var(dtrans) = alpha3 * dtrans^2 + alpha4 * (drot1^2 + drot2^2) + min_trans_var_m2
//   var(drot2)  = alpha1 * drot2^2 + alpha2 * dtrans^2 + min_rot_var_rad2
// The alphas have the same meaning as the simulator's odometry noise, so the
// harness can hand the simulator's values straight to the filter.
struct EkfOptions {
  double alpha1 = 0.01;    // rad^2/rad^2: rotation noise from rotation
  double alpha2 = 0.0005;  // rad^2/m^2: rotation noise from translation
  double alpha3 = 0.005;   // m^2/m^2: translation noise from translation
  double alpha4 = 0.0001;  // m^2/rad^2: translation noise from rotation
  double min_rot_var_rad2 = 1e-8;  // rad^2: floor added to each rotation variance per increment
  double min_trans_var_m2 = 1e-8;  // m^2: floor added to the translation variance per increment

  // Empty when valid; otherwise a message naming the first broken field.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::slam
