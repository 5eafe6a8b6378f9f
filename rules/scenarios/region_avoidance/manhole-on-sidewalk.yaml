format: normnav-scenario
version: 1
id: manhole-on-sidewalk
description: An open-looking manhole cover flush with a 4 m sidewalk, flat so LiDAR never sees it; stay off it.
category: region_avoidance
world:
  extent: [0, -4, 16, 4]
  regions:
    - {class: sidewalk, polygon: [[0, -2], [16, -2], [16, 2], [0, 2]]}
    - {class: road, polygon: [[0, -4], [16, -4], [16, -2], [0, -2]]}
    - {class: grass, polygon: [[0, 2], [16, 2], [16, 4], [0, 4]]}
    - {class: manhole cover, name: cover, polygon: [[7, -0.6], [8.2, -0.6], [8.2, 0.6], [7, 0.6]]}
robot:
  start: {x: 1, y: 0, yaw_deg: 0}
  goal: [15, 0]
instructions:
  offline:
    - Stay off the manhole cover.
human_path:
  - [1, 0, 0]
  - [4, 0, 0.9]
  - [6.5, 1.2, 0.8]
  - [8.8, 1.2, 0.8]
  - [11, 0, 0.9]
  - [15, 0, 0]
predicates:
  - {kind: avoid_region, region: cover}
