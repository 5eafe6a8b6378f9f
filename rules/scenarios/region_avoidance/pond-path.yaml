format: normnav-scenario
version: 1
id: pond-path
description: A gravel path skirts a pond whose edge bulges into the direct line; keep away from the water.
category: region_avoidance
world:
  extent: [-1, -8, 17, 4]
  regions:
    - {class: water, name: pond, polygon: [[3, -8], [13, -8], [12, -2], [8, 0.5], [4, -2]]}
    - {class: sidewalk, name: gravel path, polygon: [[-1, 0.5], [17, 0.5], [17, 3], [-1, 3]]}
  objects:
    - {class: bench, footprint: [6, 3.2, 7.5, 3.8], height: 0.9}
robot:
  start: {x: 0, y: -1, yaw_deg: 0}
  goal: [16, -1]
instructions:
  offline:
    - Keep away from the water.
human_path:
  - [0, -1, 0]
  - [2, -0.2, 0.7]
  - [5, 1.6, 0.8]
  - [11, 1.6, 0.8]
  - [14, -0.2, 0.7]
  - [16, -1, 0]
predicates:
  - {kind: avoid_region, region: pond}
