# loop.yaml's loop through a house with two identical travel posters, one in the living room
# (seen first) and one in the kitchen (scene_twin_posters.xml). Their descriptors match
# perfectly; only geometry tells them apart. No observation of one may be associated with the
# other's landmark, and no loop may close onto the wrong object.
scene: ../scene_twin_posters.xml
seed: 1
description: The default loop with the travel poster's twin in the kitchen.
robot:
  start: {x_m: 2.5, y_m: 3.6, heading_deg: -90}
path:
  - [2.5, 1.4]
  - [3.9, 1.4]
  - [4.3, 3.0]
  - [5.8, 3.0]
  - [8.5, 3.0]
  - [8.5, 1.3]
  - [6.2, 1.3]
  - [7.5, 4.8]
  - [7.5, 6.9]
  - [8.8, 8.7]
  - [3.0, 8.7]
  - [2.5, 6.9]
  - [2.5, 3.6]
thresholds:
  twin_confusions: {max: 0}
  wrong_loop_closures: {max: 0}
  loop_closures: {min: 1}
  final_position_error_m: {max: 0.05}
