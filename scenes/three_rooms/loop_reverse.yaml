# loop.yaml driven the other way round: the same start pose (facing the living
# room's posters), the rooms in the opposite order, and back to the start pose —
# the last 0.3 m leg turns the robot to face the posters again, so the loop can
# close as it does in loop.yaml.
scene: scene.xml
seed: 2
description: The default loop in the other direction.
robot:
  start: {x_m: 2.5, y_m: 3.6, heading_deg: -90}
path:
  - [2.5, 6.9]
  - [3.0, 8.7]
  - [8.8, 8.7]
  - [7.5, 6.9]
  - [7.5, 4.8]
  - [6.2, 1.3]
  - [8.5, 1.3]
  - [8.5, 3.0]
  - [5.8, 3.0]
  - [4.3, 3.0]
  - [3.9, 1.4]
  - [2.5, 1.4]
  - [2.5, 3.9]
  - [2.5, 3.6]
thresholds:
  final_position_error_m: {max: 0.05}
  final_heading_error_deg: {max: 1.0}
  ate_rmse_m: {max: 0.10}
  odometry_final_position_error_m: {min: 0.5}
