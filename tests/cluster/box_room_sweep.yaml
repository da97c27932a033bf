# Four seeds of the box room: the sweep tests/cluster/slurm_sweep_test.sh runs
# through Slurm and locally, and whose summaries must match byte for byte.
scenarios: [box_room.yaml]
seeds: 1-4
gates:
  pass_rate: {min: 0.0}
