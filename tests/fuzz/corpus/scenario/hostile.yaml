scene: s.xml
seed: 5
seed: 6
robot: {start: {x_m: 1, y_m: 1, heading_deg: 0}}
path: [[2, 2]]
camera: {width_px: "320"}
? [a, b]
: 1
