# Where the accuracy is lost on apartments the defaults were not tuned on, on
# the TRAIN set (salsa generate seeds 0-9: tune here, never on the test set):
# each apartment's default loop with the filter's real association and
# odometry, with the truth's association (oracle.known_association), with
# noise-free odometry (oracle.perfect_odometry), and with both, at noise seed 1
# (40 trials). No gates: the README's apartment error-budget table comes from
# its summary. The front-end cache builds each apartment's front end once:
#   build/harness/salsa sweep scenes/sweeps/generated_train_budget.yaml --out runs/generated-train-budget -j 2 --frontend-cache runs/frontend-cache
generated: {set: train, seeds: 0-9, scenario: loop}
seeds: 1
grid:
  oracle.known_association: [false, true]
  oracle.perfect_odometry: [false, true]
