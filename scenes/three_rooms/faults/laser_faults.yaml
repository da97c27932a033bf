# quick.yaml's loop with the laser silent for 5 s, then 15 % of its beams returning a
# short range off nothing for the rest of the run: the grid degrades gracefully. Over
# seeds 1-5 the online grid's precision is within 0.007 of quick.yaml's at the same seed
# (at seed 2 both are below 0.9: 0.852 and 0.858, the trajectory's error, not the laser's).
description: Laser dropout from 4 s to 9 s, spurious returns from 10 s.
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
  - {type: laser_dropout, from_s: 4, to_s: 9}
  - {type: laser_spurious, from_s: 10, fraction: 0.15}
thresholds:
  fault_scans_dropped: {min: 50}
  fault_spurious_returns: {min: 1000}
  map_occupied_precision: {min: 0.90}
  final_position_error_m: {max: 0.05}
