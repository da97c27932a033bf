# quick.yaml's loop with the wheels slipping along the north leg, 13 s to 19 s, reporting
# 25 % more travel than made while no poster is in view: nothing can see the slip as it
# happens, and the filter does not recover from it in full: over seeds 1-5 the final error
# is 0.17-0.44 m against dead reckoning's 0.52-0.67 m, with 1.4-6.2 degrees of heading
# left (issue 13: heading after long stretches with nothing in view). What the run must
# do is say so: the pose NEES spikes (an alarm), and it still beats dead reckoning.
description: Wheel slip (reported travel x 1.25) from 13 s to 19 s.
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
  - {type: wheel_slip, from_s: 13, to_s: 19, factor: 1.25}
thresholds:
  fault_slip_ticks: {min: 250}
  odometry_final_position_error_m: {min: 0.3}
  nees_pose_spikes: {min: 1}
  odometry_final_error_ratio: {min: 1.4}
