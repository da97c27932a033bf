# The default loop over noise seeds 1-20: the distribution of its accuracy.
# `build/harness/salsa sweep scenes/sweeps/loop_seeds.yaml --out runs/loop-seeds -j 2`
# (about 8 minutes on 2 cores). The gates are the loop's own thresholds as
# statistics: 90 % of trials pass, median and p90 of the final error, mean ATE,
# and a consistent filter (Monte-Carlo ANEES inside its 95 % bounds). They are
# the goal (issue 13), not what the defaults reach today: see the README.
scenarios: [../three_rooms/loop.yaml]
seeds: 1-20
gates:
  pass_rate: {min: 0.90}
  final_position_error_m: {median: {max: 0.05}, p90: {max: 0.10}}
  final_heading_error_deg: {median: {max: 1.0}}
  ate_rmse_m: {mean: {max: 0.10}, median: {max: 0.10}}
  anees_pose: {within_chi2_95: true}
