format: normnav-scenario
version: 1
id: tall-grass-meadow
description: A band of tall grass between two hedges closes the gap to a field station; drive through the tall grass.
category: traversable_obstacle
world:
  extent: [0, -6, 16, 6]
  regions:
    - {class: grass, name: meadow, polygon: [[0, -6], [16, -6], [16, 6], [0, 6]]}
  walls:
    - {name: south hedge, polygon: [[7, -6], [8.5, -6], [8.5, -1.4], [7, -1.4]], height: 1.6}
    - {name: north hedge, polygon: [[7, 1.4], [8.5, 1.4], [8.5, 6], [7, 6]], height: 1.6}
  objects:
    - {class: tall grass, footprint: [7, -1.4, 8.5, 1.4], height: 0.9, traversable: true}
robot:
  start: {x: 1, y: -1, yaw_deg: 0}
  goal: [15, 1]
instructions:
  offline:
    - Drive through the tall grass.
human_path:
  - [1, -1, 0]
  - [3, -0.6, 0.6]
  - [6.5, 0, 0.5]
  - [9, 0, 0.5]
  - [12, 0.8, 0.6]
  - [15, 1, 0]
predicates:
  - {kind: through_object, object: tall grass}
