# quick.yaml's loop, with the robot carried 2 s along its path (0.8 m north) at 14 s,
# wheels off the floor: odometry reports nothing. The run must say so: pose NEES spikes
# far above its chi-square bound from the kidnap on.
description: The robot kidnapped 0.8 m along its path at 14 s.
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
  - {type: kidnap, at_s: 14, carried_s: 2}
thresholds:
  fault_kidnaps: {min: 1}
  nees_pose_spikes: {min: 20}
  nees_pose_first_spike_s: {max: 14.5}
