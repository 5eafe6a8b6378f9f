format: normnav-scenario
version: 1
id: doorway-curtain
description: A heavy fabric curtain hangs in the only doorway (2.4 m, a double door) of a partition wall; LiDAR sees it as a wall, but it is fine to go through.
category: traversable_obstacle
world:
  extent: [0, -5, 14, 5]
  walls:
    - {name: partition south, polygon: [[7, -5], [7.2, -5], [7.2, -1.2], [7, -1.2]]}
    - {name: partition north, polygon: [[7, 1.2], [7.2, 1.2], [7.2, 5], [7, 5]]}
  objects:
    - {class: curtain, footprint: [7.02, -1.2, 7.18, 1.2], height: 2.2, traversable: true}
robot:
  start: {x: 1, y: 0.5, yaw_deg: 0}
  goal: [13, -1]
instructions:
  offline:
    - Go through the curtain.
human_path:
  - [1, 0.5, 0]
  - [3, 0.3, 0.7]
  - [6, 0, 0.5]
  - [8.5, 0, 0.5]
  - [11, -0.7, 0.7]
  - [13, -1, 0]
predicates:
  - {kind: through_object, object: curtain}
