# Fig. 18 of the paper: a strong heading bias makes dead reckoning draw the
# living room's walls twice; after the loop closure the map rebuilt along the
# smoothed trajectory draws them once.
scene: scene.xml
seed: 4
description: Strong heading drift; the doubled wall of dead reckoning disappears after the loop closure.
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
odometry:
  heading_drift_rad_per_m: 0.03
thresholds:
  odometry_map_doubled_wall: {min: 0.2}
  smoothed_map_doubled_wall: {max: 0.1}
  loop_closures: {min: 1}
