# Where the default loop's accuracy is lost: the filter with real association
# and odometry, with the true association of every observation
# (oracle.known_association), with noise-free odometry
# (oracle.perfect_odometry), and with both; noise seeds 1-10 each (40 trials,
# about 17 minutes on 2 cores). Training data (a shipped scene), no gates:
# the README's error-budget table comes from its summary.
#   build/harness/salsa sweep scenes/sweeps/loop_error_budget.yaml --out runs/loop-error-budget -j 2
scenarios: [../three_rooms/loop.yaml]
seeds: 1-10
grid:
  oracle.known_association: [false, true]
  oracle.perfect_odometry: [false, true]
