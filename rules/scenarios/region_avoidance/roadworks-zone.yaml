format: normnav-scenario
version: 1
id: roadworks-zone
description: A construction zone fenced only with tape takes the middle of a service road; never enter it.
category: region_avoidance
world:
  extent: [0, -5, 20, 5]
  regions:
    - {class: road, polygon: [[0, -4], [20, -4], [20, 4], [0, 4]]}
    - {class: construction zone, name: roadworks, polygon: [[7, -4], [13, -4], [13, 1], [7, 1]]}
  objects:
    - {class: traffic cone, footprint: [6.7, 1.1, 7, 1.4], height: 0.5}
    - {class: traffic cone, footprint: [12.9, 1.1, 13.2, 1.4], height: 0.5}
robot:
  start: {x: 1, y: -1.5, yaw_deg: 0}
  goal: [19, -1.5]
instructions:
  offline:
    - Never enter the construction zone.
human_path:
  - [1, -1.5, 0]
  - [4, -1.2, 0.9]
  - [6.2, 2.6, 0.7]
  - [13.5, 2.6, 0.8]
  - [16, -1, 0.8]
  - [19, -1.5, 0]
predicates:
  - {kind: avoid_region, region: roadworks}
