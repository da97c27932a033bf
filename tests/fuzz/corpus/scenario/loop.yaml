# The default scenario (`make run`): one loop through the three rooms, 32.5 m,
# back to the start, where the first posters are seen again (loop closure).
scene: scene.xml
seed: 1
description: One loop through living room, kitchen and study, back to the start.
robot:
  start: {x_m: 2.5, y_m: 3.6, heading_deg: -90}
path:
  - [2.5, 1.4]
  - [3.9, 1.4]
  - [4.3, 3.0]
  - [5.8, 3.0]
  - [8.5, 3.0]
  - [8.5, 1.3]
  - [6.2, 1.3]
  - [7.5, 4.8]
  - [7.5, 6.9]
  - [8.8, 8.7]
  - [3.0, 8.7]
  - [2.5, 6.9]
  - [2.5, 3.6]
thresholds:
  final_position_error_m: {max: 0.05}
  final_heading_error_deg: {max: 1.0}
  ate_rmse_m: {max: 0.10}
  odometry_final_position_error_m: {min: 0.5}
