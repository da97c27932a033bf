# The statistical accuracy check `make test` runs (ctest accuracy.sweep.ci_loop):
# the default loop over noise seeds 1-4, gated on the loop's own bounds as
# statistics over the seeds. It does not gate the pass rate or the Monte-Carlo
# ANEES: today 8 of 20 seeds meet every threshold of the loop (mostly the ATE
# bound) and the filter is about five times too cautious (ANEES 0.61 against
# [2.02, 4.17] over seeds 1-20; scenes/sweeps/loop_seeds.yaml gates both, and
# misses them). Raising this check to those gates is issue 13's goal.
scenarios: [../three_rooms/loop.yaml]
seeds: 1-4
gates:
  final_position_error_m: {median: {max: 0.05}, p90: {max: 0.10}}
  final_heading_error_deg: {median: {max: 1.0}}
  ate_rmse_m: {median: {max: 0.10}}
  odometry_final_position_error_m: {median: {min: 0.5}}
