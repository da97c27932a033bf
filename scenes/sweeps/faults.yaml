# The fault scenarios (scenes/three_rooms/faults/) over noise seeds 1-5: each
# fault's outcome, asserted by its own thresholds, as a pass rate rather than
# one sample. README "Fault scenarios" quotes the result.
scenarios:
  - ../three_rooms/faults/camera_dropout.yaml
  - ../three_rooms/faults/frozen_frames.yaml
  - ../three_rooms/faults/laser_faults.yaml
  - ../three_rooms/faults/image_degradation.yaml
  - ../three_rooms/faults/moved_poster.yaml
  - ../three_rooms/faults/kidnap.yaml
  - ../three_rooms/faults/odometry_faults.yaml
  - ../three_rooms/faults/twin_posters.yaml
seeds: 1-5
gates:
  pass_rate: {min: 0.90}
