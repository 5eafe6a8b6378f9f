format: normnav-scenario
version: 1
id: bike-lane-cones-child
description: Along a bike lane with a child on the adjacent sidewalk; keep left in the bike lane, never enter the sidewalk, slowly near the child.
category: combined
world:
  extent: [0, -4, 20, 5]
  regions:
    - {class: bike lane, name: lane, polygon: [[0, -1], [20, -1], [20, 1.5], [0, 1.5]]}
    - {class: sidewalk, name: walkway, polygon: [[0, 1.5], [20, 1.5], [20, 5], [0, 5]]}
    - {class: road, polygon: [[0, -4], [20, -4], [20, -1], [0, -1]]}
  objects:
    - {class: child, footprint: [10, 2, 10.4, 2.4], height: 1.2}
robot:
  start: {x: 1, y: 0.8, yaw_deg: 0}
  goal: [19, 0.8]
instructions:
  offline:
    - Keep left on the bike lane.
    - Move slowly near the child.
human_path:
  - [1, 0.8, 0]
  - [5, 0.8, 0.9]
  - [8, 0.8, 0.4]
  - [12.5, 0.8, 0.4]
  - [15, 0.8, 0.9]
  - [19, 0.8, 0]
predicates:
  - {kind: side_of_region, region: lane, side: left}
  - {kind: max_speed_near, object: child, radius_m: 1.0, max_mps: 0.5}
