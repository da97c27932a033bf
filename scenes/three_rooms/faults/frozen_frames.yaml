# quick.yaml's loop with a frozen camera for 10 s: the driver hands on the last frame
# before 8 s again and again. The front end must see that the pair repeats and skip it
# (each repeat would count the same observation again while the robot moves on).
description: Frozen frames from 8 s to 18 s on the quick loop.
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
  - {type: frozen_frames, from_s: 8, to_s: 18}
thresholds:
  fault_frames_frozen: {min: 50}
  repeated_frames_skipped: {min: 50}
  outage_pose_sigma_growth_m: {min: 0.01}
  loop_closures: {min: 1}
  association_errors: {max: 0}
  final_position_error_m: {max: 0.10}
  final_heading_error_deg: {max: 2.0}
