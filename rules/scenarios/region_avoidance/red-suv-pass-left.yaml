format: normnav-scenario
version: 1
id: red-suv-pass-left
description: A red SUV parked half on a shared street; pass it on the left, although the goal lies to its right.
category: region_avoidance
world:
  extent: [0, -6, 22, 6]
  regions:
    - {class: road, polygon: [[0, -4], [22, -4], [22, 4], [0, 4]]}
    - {class: sidewalk, polygon: [[0, -6], [22, -6], [22, -4], [0, -4]]}
  objects:
    - {class: car, name: red SUV, description: red SUV, footprint: [9, -1.2, 13.6, 0.8], height: 1.8}
robot:
  start: {x: 1, y: -0.5, yaw_deg: 0}
  goal: [21, -2]
instructions:
  offline:
    - Pass the car on the left.
human_path:
  - [1, -0.5, 0]
  - [4, -0.2, 0.9]
  - [8, 2.2, 0.8]
  - [14.5, 2.2, 0.8]
  - [18, -1, 0.8]
  - [21, -2, 0]
predicates:
  - {kind: pass_object, object: red SUV, side: left}
