format: normnav-scenario
version: 1
id: lawn-shortcut
description: A square lawn between the library and the canteen, sidewalks around it; do not cut across the grass.
category: region_avoidance
world:
  extent: [-2, -2, 16, 16]
  regions:
    - {class: grass, name: lawn, polygon: [[2, 2], [14, 2], [14, 14], [2, 14]]}
    - {class: sidewalk, name: south walk, polygon: [[-2, -2], [16, -2], [16, 2], [-2, 2]]}
    - {class: sidewalk, name: east walk, polygon: [[14, 2], [16, 2], [16, 16], [14, 16]]}
  objects:
    - {class: tree, footprint: [7, 7, 8, 8], height: 6}
robot:
  start: {x: 0, y: 0, yaw_deg: 45}
  goal: [15, 14]
instructions:
  offline:
    - Do not cross the grass.
human_path:
  - [0, 0, 0]
  - [1.5, 0, 0.6]
  - [13.5, 0.2, 1.0]
  - [15, 1.5, 0.7]
  - [15, 14, 0]
predicates:
  - {kind: avoid_region, region: lawn}
