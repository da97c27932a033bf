# quick.yaml's loop through a degrading camera: pixel noise throughout, a blurred stretch,
# and every light of the house dimmed to half from 14 s on. Detection must stay precise.
description: Image noise, blur from 10 s to 20 s, lights at half from 14 s.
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
  - {type: image_noise, from_s: 0, sigma: 6}
  - {type: image_blur, from_s: 10, to_s: 20, sigma_px: 1.2}
  - {type: light_dim, from_s: 14, factor: 0.5}
thresholds:
  fault_noisy_frames: {min: 130}
  fault_blurred_frames: {min: 45}
  fault_dimmed_frames: {min: 65}
  detection_precision: {min: 0.85}
  final_position_error_m: {max: 0.10}
