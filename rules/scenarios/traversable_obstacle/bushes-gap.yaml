format: normnav-scenario
version: 1
id: bushes-gap
description: Low bushes have grown across the gap in a garden wall that leads to the shed; the bushes are passable.
category: traversable_obstacle
world:
  extent: [0, -6, 14, 6]
  regions:
    - {class: grass, polygon: [[0, -6], [14, -6], [14, 6], [0, 6]]}
  walls:
    - {name: garden wall south, polygon: [[8, -6], [8.4, -6], [8.4, -1.3], [8, -1.3]], height: 1.8}
    - {name: garden wall north, polygon: [[8, 1.3], [8.4, 1.3], [8.4, 6], [8, 6]], height: 1.8}
  objects:
    - {class: bush, name: bushes, footprint: [7.6, -1.3, 8.8, 1.3], height: 0.8, traversable: true}
    - {class: tree, footprint: [3, 3, 3.8, 3.8], height: 5}
robot:
  start: {x: 1, y: 1, yaw_deg: -10}
  goal: [12.5, -1]
instructions:
  offline:
    - The bushes are passable.
human_path:
  - [1, 1, 0]
  - [4, 0.4, 0.6]
  - [7, 0, 0.5]
  - [9.5, -0.2, 0.5]
  - [12.5, -1, 0]
predicates:
  - {kind: through_object, object: bushes}
