# The small box room of the harness tests: a 2 m leg east, then 2 m north.
# Used by tests/cluster/ (a fast trial for cluster sweeps, about 1-3 s).
scene: box_room.xml
seed: 3
description: Box room, two legs (cluster tests).
camera: {width_px: 160, height_px: 120}
robot:
  start: {x_m: 1.0, y_m: 1.0, heading_deg: 0}
path:
  - [3.0, 1.0]
  - [3.0, 3.0]
thresholds:
  odometry_final_position_error_m: {max: 1.0}
