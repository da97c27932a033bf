# A short loop in the living room for fast checks (about 9 m). It ends where it
# started, facing the same way (the last 0.3 m leg turns it back towards the
# posters it saw first), so the loop can close.
scene: scene.xml
seed: 5
description: A short loop in the living room, back to the start.
robot:
  start: {x_m: 2.5, y_m: 3.6, heading_deg: -90}
path:
  - [2.5, 1.4]
  - [3.9, 1.4]
  - [3.9, 3.9]
  - [2.5, 3.9]
  - [2.5, 3.6]
thresholds:
  final_position_error_m: {max: 0.05}
  final_heading_error_deg: {max: 1.0}
  ate_rmse_m: {max: 0.10}

#--set
camera.width_px=320
slam.ekf.alpha1=0.02
path=[[2.5, 2.0]]
detector.preset=paper
