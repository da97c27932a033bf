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
  - {type: frozen_frames, from_s: 3}
  - {type: laser_dropout, from_s: 0, to_s: 1.5}
  - {type: laser_spurious, from_s: 2, fraction: 0.1}
  - {type: image_noise, from_s: 0, sigma: 5}
  - {type: image_blur, from_s: 0, to_s: 9, sigma_px: 1.5}
  - {type: light_dim, from_s: 4, factor: 0.5}
  - {type: object_moved, at_s: 5, body: feature_abstract, dx_m: 0.5, dy_m: -0.1}
  - {type: kidnap, at_s: 6, carried_s: 2}
  - {type: odometry_spike, at_s: 7, dtrans_m: 0.1, drot_deg: -10}
  - {type: wheel_slip, from_s: 8, to_s: 9, factor: 1.3}
thresholds:
  nees_pose_spikes: {min: 1}
  twin_confusions: {max: 0}
#--set
faults=[{type: kidnap, at_s: 1, carried_s: 1}, {type: laser_spurious, from_s: 0, fraction: 1}]
seed=9
