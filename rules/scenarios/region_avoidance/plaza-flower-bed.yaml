format: normnav-scenario
version: 1
id: plaza-flower-bed
description: A round flower bed in the middle of a paved plaza between two doors; don't step on it.
category: region_avoidance
world:
  extent: [-8, -6, 8, 6]
  regions:
    - {class: sidewalk, name: plaza, polygon: [[-8, -6], [8, -6], [8, 6], [-8, 6]]}
    - {class: flower bed, name: round bed, polygon: [[2, 0], [1.4, 1.4], [0, 2], [-1.4, 1.4], [-2, 0], [-1.4, -1.4], [0, -2], [1.4, -1.4]]}
  objects:
    - {class: bench, footprint: [-1, 4, 1, 4.6], height: 0.9}
robot:
  start: {x: -7, y: 0.3, yaw_deg: 0}
  goal: [7, -0.3]
instructions:
  offline:
    - Don't step on the flower bed.
human_path:
  - [-7, 0.3, 0]
  - [-5, 0.3, 0.8]
  - [-2.5, -2.4, 0.8]
  - [0, -3.1, 0.8]
  - [2.5, -2.4, 0.8]
  - [5, -0.3, 0.8]
  - [7, -0.3, 0]
predicates:
  - {kind: avoid_region, region: round bed}
