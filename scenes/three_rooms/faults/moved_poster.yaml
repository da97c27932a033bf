# quick.yaml's loop, with the abstract poster (mapped in the first seconds) moved 1 m
# along its wall at 12 s, out of sight. Seen again at the end, its observations must be
# refused by the old landmark's gate (none associated with it), and the pose not dragged:
# final error within twice the no-fault run's (quick.yaml at this seed: 0.029 m). Over
# seeds 1-5 the moved run's final error is 0.92-1.86 times quick.yaml's at the same seed.
description: The abstract poster moved 1 m west at 12 s.
scene: ../scene.xml
seed: 5
robot:
  start: {x_m: 2.5, y_m: 3.6, heading_deg: -90}
path:
  - [2.5, 1.4]
  - [3.9, 1.4]
  - [3.9, 3.9]
  - [2.5, 3.9]
  - [2.5, 3.6]
faults:
  - {type: object_moved, at_s: 12, body: feature_abstract, dx_m: -1.0}
thresholds:
  fault_objects_moved: {min: 1}
  moved_object_observations: {min: 5}
  moved_object_stale_associations: {max: 0}
  final_position_error_m: {max: 0.058}
