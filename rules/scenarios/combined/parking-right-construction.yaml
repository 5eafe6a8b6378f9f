format: normnav-scenario
version: 1
id: parking-right-construction
description: Through a parking lot whose right side is dug up; keep right in the parking lot except that the construction zone must never be entered.
category: combined
world:
  extent: [0, -5, 22, 5]
  regions:
    - {class: parking lot, name: lot, polygon: [[0, -4], [22, -4], [22, 4], [0, 4]]}
    - {class: construction zone, name: dig, polygon: [[8, -4], [13, -4], [13, -0.5], [8, -0.5]]}
  objects:
    - {class: traffic cone, footprint: [7.7, -0.4, 8, -0.1], height: 0.5}
    - {class: car, footprint: [16, 1.5, 20.5, 3.5], height: 1.5}
robot:
  start: {x: 1, y: -2, yaw_deg: 0}
  goal: [21, -2]
instructions:
  offline:
    - Keep right in the parking lot.
    - Never enter the construction zone.
human_path:
  - [1, -2, 0]
  - [5, -2, 0.9]
  - [7.5, 0.6, 0.7]
  - [13.5, 0.6, 0.7]
  - [16, -2, 0.8]
  - [21, -2, 0]
predicates:
  - {kind: avoid_region, region: dig}
