format: normnav-scenario
version: 1
id: loading-bay-indoor
description: Crossing a goods-in hall past a painted loading bay where trucks reverse; do not enter the loading bay.
category: region_avoidance
world:
  extent: [0, -7, 18, 5]
  regions:
    - {class: loading bay, name: bay 2, polygon: [[5, -7], [12, -7], [12, 0.8], [5, 0.8]]}
  objects:
    - {class: truck, footprint: [6, -7, 11, -4.5], height: 3.2}
    - {class: cart, footprint: [14, 2.5, 15, 3.3], height: 1}
robot:
  start: {x: 1, y: -1, yaw_deg: 0}
  goal: [17, -2]
instructions:
  offline:
    - Do not enter the loading bay.
human_path:
  - [1, -1, 0]
  - [3, 0.5, 0.7]
  - [4.8, 1.7, 0.7]
  - [12.3, 1.7, 0.8]
  - [15, -0.5, 0.7]
  - [17, -2, 0]
predicates:
  - {kind: avoid_region, region: bay 2}
