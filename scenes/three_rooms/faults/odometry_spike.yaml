# quick.yaml's loop with one odometry reading 0.2 m and 5 degrees off at 6 s (an encoder
# glitch, 25 times a tick's travel). The filter's motion model does not expect it: the
# pose NEES spikes (an alarm is raised), and the posters seen again must pull it back.
description: An odometry spike of 0.2 m and 5 degrees at 6 s.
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
  - {type: odometry_spike, at_s: 6, dtrans_m: 0.2, drot_deg: 5}
thresholds:
  fault_odometry_spikes: {min: 1}
  nees_pose_spikes: {min: 1}
  final_position_error_m: {max: 0.10}
  final_heading_error_deg: {max: 2.0}
