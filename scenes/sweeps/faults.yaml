# The fault scenarios (scenes/three_rooms/faults/) over noise seeds 1-5. Each
# scenario's thresholds hold at its file seed (make test); here, over all 45
# trials, the outcomes no seed may break: no twin confusion, no stale
# association with a moved object, no loop closed onto the wrong object. The
# pass rate of the scenarios' own thresholds is reported, not gated: some are
# bounds relative to the no-fault run at the file seed, and quick.yaml itself
# misses its bounds at seed 2 (README "Fault scenarios" has the per-scenario
# figures and the paired comparison with quick.yaml).
scenarios:
  - ../three_rooms/faults/camera_dropout.yaml
  - ../three_rooms/faults/frozen_frames.yaml
  - ../three_rooms/faults/laser_faults.yaml
  - ../three_rooms/faults/image_degradation.yaml
  - ../three_rooms/faults/moved_poster.yaml
  - ../three_rooms/faults/kidnap.yaml
  - ../three_rooms/faults/odometry_spike.yaml
  - ../three_rooms/faults/wheel_slip.yaml
  - ../three_rooms/faults/twin_posters.yaml
seeds: 1-5
gates:
  twin_confusions: {max: {max: 0}}
  moved_object_stale_associations: {max: {max: 0}}
  wrong_loop_closures: {max: {max: 0}}
