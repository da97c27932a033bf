# quick.yaml's loop with the camera dark for 10 s (the east and north legs): the filter
# coasts on odometry, its pose covariance grows, nothing is associated; back at the start
# the posters seen first close the loop.
description: Camera dropout from 8 s to 18 s on the quick loop.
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
  - {type: camera_dropout, from_s: 8, to_s: 18}
thresholds:
  fault_frames_dropped: {min: 50}
  outage_pose_sigma_growth_m: {min: 0.01}
  loop_closures: {min: 1}
  association_errors: {max: 0}
  final_position_error_m: {max: 0.10}
  final_heading_error_deg: {max: 2.0}
