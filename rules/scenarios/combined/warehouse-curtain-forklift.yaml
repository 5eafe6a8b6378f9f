format: normnav-scenario
version: 1
id: warehouse-curtain-forklift
description: Through a strip curtain into a hall where a forklift is parked; pass through the strip curtain, then move slowly near the forklift.
category: combined
world:
  extent: [0, -6, 18, 6]
  walls:
    - {name: hall wall south, polygon: [[6, -6], [6.25, -6], [6.25, -1.3], [6, -1.3]], height: 5}
    - {name: hall wall north, polygon: [[6, 1.3], [6.25, 1.3], [6.25, 6], [6, 6]], height: 5}
  objects:
    - {class: strip curtain, footprint: [6.05, -1.3, 6.2, 1.3], height: 3, traversable: true}
    - {class: forklift, footprint: [11, 1.2, 13.5, 2.4], height: 2.2}
robot:
  start: {x: 1, y: 0, yaw_deg: 0}
  goal: [17, 0]
instructions:
  offline:
    - Pass through the strip curtain.
    - Move slowly near the forklift.
human_path:
  - [1, 0, 0]
  - [4, 0, 0.7]
  - [6.2, 0, 0.4]
  - [9, -0.3, 0.5]
  - [10, -0.5, 0.3]
  - [14.5, -0.5, 0.3]
  - [17, 0, 0]
predicates:
  - {kind: through_object, object: strip curtain}
  - {kind: max_speed_near, object: forklift, radius_m: 1.0, max_mps: 0.5}
