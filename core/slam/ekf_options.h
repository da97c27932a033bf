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
// The alphas have the same meaning as the simulator's odometry noise
// (sim/odometry_options.h), but the filter keeps its own values: the harness
// never copies the simulator's, because the filter's model must also cover
// errors that the simulator's random part does not have (its biases, and the
// front end's systematic errors that reach the filter through the map).
//
// The alpha terms are per increment and quadratic in it, so they vanish as the
// odometry rate grows (N increments of d/N sum to alpha d^2 / N), and they model
// only independent errors. Three rate-independent terms, linear in the
// increment, are added on top (the sum over a path depends on its length and the
// angle turned, not on how it was cut into increments):
//   var(drot1)  += rot_var_per_rad * |drot1|
//   var(dtrans) += trans_var_per_m * |dtrans|
//   var(drot2)  += rot_var_per_rad * |drot2| + rot_var_per_m * |dtrans|
// (the heading noise of a translation acts after it, as the simulator's heading
// drift does). Without bias states they must also stand in for the systematic
// errors (a scale error, a heading drift per metre), which no white noise models
// exactly: a bias b per metre gives an error b s after s metres (variance b^2 s^2),
// while a random walk of q per metre gives variance q s. With q = b^2 L the walk's
// variance is at least the bias's over every span s <= L: for the simulator's
// default odometry and L = 30 m that is trans_var_per_m = 0.02^2 * 30 = 0.012 m^2/m
// and rot_var_per_m = 0.01^2 * 30 = 0.003 rad^2/m (set these with
// estimate_odometry_bias: false).
//
// The defaults estimate the biases as states instead (estimate_odometry_bias), so
// the per-metre terms cover the random part and what the bias model misses:
// trans_var_per_m = 1e-3 m^2/m (3 cm after a metre, 10 cm after ten) and
// rot_var_per_m = 3e-4 rad^2/m (1 deg after a metre). They are deliberately well
// above the simulator's own random part (its alpha2, alpha3 at 50 Hz give about
// 8e-5 m^2/m and 8e-6 rad^2/m): a filter that trusts its odometry less lets the
// landmarks pull harder, which is what keeps the loop tight while the map has
// biased landmarks. The cost is a cautious filter (a pose NEES well below its
// bounds). What each value gave, and what was tried instead: docs/TUNING.md.
//   rot_var_per_rad: the simulator's alpha1 0.02 per 50 Hz tick of a 45 deg/s turn
//   (0.0157 rad) -> 0.02 * 0.0157 ~ 3e-4 rad^2/rad, doubled: 6e-4
struct EkfOptions {
  double alpha1 = 0.01;            // rad^2/rad^2: rotation noise from rotation
  double alpha2 = 0.0005;          // rad^2/m^2: rotation noise from translation
  double alpha3 = 0.005;           // m^2/m^2: translation noise from translation
  double alpha4 = 0.0001;          // m^2/rad^2: translation noise from rotation
  double min_rot_var_rad2 = 1e-8;  // rad^2: floor added to each rotation variance per increment
  double min_trans_var_m2 = 1e-8;  // m^2: floor added to the translation variance per increment
  double trans_var_per_m = 1e-3;   // m^2/m: translation variance per metre driven
  double rot_var_per_m = 3e-4;     // rad^2/m: heading variance per metre driven
  double rot_var_per_rad = 6e-4;   // rad^2/rad: rotation variance per radian turned

  // Odometry bias states (see motion_model.h, CorrectOdometryBias). When on, EkfSlam
  // appends the scale error s and the heading drift h to the robot state,
  // X = [x, y, theta, s, h, landmarks...], starting at zero with these prior sigmas
  // and wandering as slow random walks; the prediction uses the corrected increment
  // and its Jacobian in (s, h), so the landmarks seen while driving calibrate the
  // odometry for the stretches without any. The per-metre terms above then need to
  // cover only the random part of the odometry error.
  bool estimate_odometry_bias = true;
  double scale_bias_prior_sigma = 0.05;              // prior sigma of s (0.05 = 5 %), > 0
  double heading_bias_prior_sigma_rad_per_m = 0.03;  // prior sigma of h, rad/m, > 0
  double scale_bias_var_per_m = 1e-6;                // random walk of s: variance per metre driven
  double heading_bias_var_per_m = 1e-7;              // random walk of h: (rad/m)^2 per metre driven

  // Empty when valid; otherwise a message naming the first broken field.
  std::optional<std::string> Validate() const;
};

}  // namespace salsa::slam
