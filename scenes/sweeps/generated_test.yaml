# The first ten apartments of the test set (salsa generate, seeds 1000-1009),
# each apartment's default loop at noise seeds 1-3: 30 trials on scenes no
# default was tuned on. The gates are issue 13's goals; they miss today.
#   build/harness/salsa sweep scenes/sweeps/generated_test.yaml --out runs/generated-test -j 2
generated: {set: test, seeds: 1000-1009, scenario: loop}
seeds: 1-3
gates:
  pass_rate: {min: 0.90}
  final_position_error_m: {median: {max: 0.05}}
  final_heading_error_deg: {median: {max: 0.75}}
  landmark_rmse_m: {median: {max: 0.15}}
  object_landmark_rmse_m: {median: {max: 0.15}}
  false_landmark_frac: {median: {max: 0.10}}
  duplicate_landmark_frac: {median: {max: 0.10}}
  association_error_frac: {median: {max: 0.01}}
  wrong_loop_closures: {max: {max: 0}}
