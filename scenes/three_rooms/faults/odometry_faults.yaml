# quick.yaml's loop with an odometry spike (0.2 m and 5 degrees in one reading) at 6 s and
# the wheels slipping, reporting 25 % more travel than made, along the north leg, where no
# poster is in view. The spike alone is recovered in full (0.013 m at the end); the slip's
# 0.57 m of dead-reckoning error can only be corrected by the ranges to the posters seen
# again at the end, 3.6 m away: the bound is the paper's 20 cm (measured 0.16 m).
description: An odometry spike at 6 s and wheel slip from 13 s to 19 s.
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
  - {type: wheel_slip, from_s: 13, to_s: 19, factor: 1.25}
thresholds:
  fault_odometry_spikes: {min: 1}
  fault_slip_ticks: {min: 250}
  odometry_final_position_error_m: {min: 0.3}
  final_position_error_m: {max: 0.20}
  final_heading_error_deg: {max: 2.0}
